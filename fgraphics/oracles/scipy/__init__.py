"""scipy oracles: ``scipy.spatial.transform``, ``scipy.linalg``, ``scipy.integrate``, ``scipy.interpolate``,
``scipy.optimize`` and ``scipy.differentiate`` behind the reference's shapes and conventions."""
