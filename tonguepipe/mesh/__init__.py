"""mesh: labelled volume -> smooth surface -> linear tets; quality checks; node/element and meshio files.

Modules: ``build`` (volume -> tets at a target node count or edge length), ``quality`` (validity and
quality report; MeshError on failure), ``surface`` (outward boundary triangles, surface nodes), ``io``
(App. A.2 ``<base>_node.ascii`` / ``<base>_element.ascii`` and meshio formats), ``series`` (mesh
folders and the §4.8 mesh series), ``render`` (PNG views). Import the module you need: heavy
libraries (gmsh, pymeshlab, matplotlib) load only inside the functions that use them.
"""
