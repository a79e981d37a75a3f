"""The on-disk folders, one module each: the only code that knows their file names.

* :mod:`.model`: a model folder (``tonguepipe assign --out``): :class:`~.model.ModelDir`, read and written
  here, with its mesh as arrays (``mesh.npz``, :class:`~.model.ModelMesh`).
* :mod:`.study`: a study folder and its run folders: :class:`~.study.StudyDir`, :class:`~.study.RunDir`,
  the run-id and study-name rules, ``done.json``.
* :mod:`.folder`: :class:`~.folder.Inside`, how those folder records name a file (one line a file).

A shared leaf like :mod:`tonguepipe.errors`: every stage may import it; it imports no stage.
"""
