"""Oracles (layer 2): thin adapters to independent implementations, returning the reference's shapes.

Each adapter imports its library lazily; a missing library makes the conformance runner report *skipped*.
"""
