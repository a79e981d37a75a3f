"""tonguepipe: a command-line pipeline for finite-element research on the human tongue.

Data flows one way: anatomy -> mesh -> assign -> deck -> dispatch -> backends -> harvest -> store
-> analysis -> export. See ARCHITECTURE in the README.
"""

__version__ = "0.1.0"
