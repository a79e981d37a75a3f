"""Validation against the dissertation's own criteria: the mesh series of §4.8 (SL volume, displacement of
the front-most node, von Mises stress near the tip, the choice of the working mesh), the laminae count of
§4.6, and the solid-mechanics diagnostics of a run (J, volume change, peak stress away from the clamps).

* :mod:`.criteria`: the measures, as functions of arrays (no files);
* :mod:`.meshval`: the series run as studies (content-addressed, resumable) and its table, JSON and plots;
* :mod:`.laminae`: the §4.6 check of how many TV/VR laminae a mesh can carry;
* :mod:`.plots`: the figures (Figs. 4.10, 4.11, 4.13, 4.14 of the dissertation).
"""
