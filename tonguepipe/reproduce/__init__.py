"""The reproduction of the dissertation's studies on the validated mesh, and the report beside its numbers.

* :mod:`.parts`: the studies of Chapters 5 and 6 (D1, test, D2, D3, single muscles, SG with jaw/hyoid
  shift, hydrostat, Abd-El-Malek, Halle, hemiplegia D4/D5, the inverse loop), each on its model;
* :mod:`.job`: the resumable job: models, studies, runs, harvest and analyses, in dependency order;
* :mod:`.derived`: the designs made from other studies' results (D3 from D2's extremes in P1, the
  inverse loop's network-predicted activations);
* :mod:`.measures`: posture measures for Chapter 6's statements (tip motion, length, height, groove);
* :mod:`.dissertation`: the dissertation's numbers;
* :mod:`.report`: ``report.md`` and the self-contained ``report.html``.
"""
