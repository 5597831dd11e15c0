"""fgraphics: the reference implementation of the Further Graphics notes."""

__version__ = "0.1.0"
