"""Closed forms and quadratures written for a check, without fgraphics code (each is an independent route to
a quantity the reference computes another way)."""
