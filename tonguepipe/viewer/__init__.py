"""The browser Tongue Viewer: a static site (``site``) and a localhost server with the FE solve (``server``).

The page itself is built from ``viewer-src/`` (three.js bundled by esbuild) into ``static/``, which ships
inside the package: a user needs no Node.js, and the page loads nothing from the network.
"""

#: The folder of a study that `viewer serve` owns: the site it serves and the FE solves it ran.
VIEWER_DIR = "viewer"
