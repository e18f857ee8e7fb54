"""mjsnap: the mechanics of snap-fits, a curved elastic shell pressed into a rigid hole."""

__version__ = "0.1.0"
