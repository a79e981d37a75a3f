"""The deck templates (``*.xml``) and built-in control schemes (``schemes/*.toml``) as package data.

This folder stays at the top of the checkout, where the hand-edited data lives; pyproject.toml maps it into
the package as ``tonguepipe.templates``, so a wheel ships it and the code finds it through
``importlib.resources`` (``tonguepipe.config.templates``). Nothing here is Python but this docstring.
"""
