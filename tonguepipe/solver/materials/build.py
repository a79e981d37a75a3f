"""Build the numpy law of a material tree as read (``fe_model.MatNode``) from the class registry."""

from __future__ import annotations

import dataclasses
import importlib

from . import registry
from .base import Law
from .valuators import Mat3, Vec3


class Builder:
    """Instantiates laws and valuators; ``curve(lc, t)`` evaluates the model's load curves."""

    def __init__(self, curve):
        self.curve = curve

    def law(self, node, category: str | None = None) -> Law:
        """The law of a node, of the node's own category (or ``category`` for a node built by hand)."""
        if category and not node.category:
            node = dataclasses.replace(node, category=category)
        ci = registry.info(node.type, node.category or None)
        if ci is None or ci.category in ("vec3", "mat3"):
            raise ValueError(f"{node.where}: no law for material type {node.type!r}")
        module, cls = ci.impl.split(":")
        law = getattr(importlib.import_module(f"{__package__}.{module}"), cls)(node, self)
        if ci.category in ("elastic", "uncoupled", "fiber", "uncoupled fiber"):
            law.uncoupled = ci.category in ("uncoupled", "uncoupled fiber")
        return law

    def valuator(self, node, kind: str):
        return Mat3(node) if kind == "mat_axis" else Vec3(node)


def build_law(node, curve) -> Law:
    """The law of a top-level material."""
    return Builder(curve).law(node)
