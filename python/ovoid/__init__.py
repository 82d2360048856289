"""ovoid: certified ellipsoid separation tests and the clip checker, from Python.

``ovoid.classify(a, b)`` takes two (n, 10) float arrays in the pair CSV's column order (cx, cy,
cz, qw, qx, qy, qz, ra, rb, rc) and returns one word a row ('separated', 'touching',
'overlapping'), certified; ``ovoid.check(path, **options)`` returns the report of
``ovoid check PATH --json`` as a dict and ``ovoid.check_lines(path, **options)`` the lines of
``ovoid check PATH --json-lines`` (str, the same bytes); ``ovoid.contact``, ``ovoid.fit`` and ``ovoid.Ellipsoid``
are those of the C++ library. Bad input raises ``ovoid.Error`` (a ValueError) with ovoid's
message. ``python3 -m ovoid.batch`` checks many files on a Dask cluster.
"""
from ._ovoid import Ellipsoid, Error, check, check_lines, classify, classify_pair, contact, fit

__all__ = ["Ellipsoid", "Error", "check", "check_lines", "classify", "classify_pair", "contact", "fit"]
