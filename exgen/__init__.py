"""exgen: randomized control-systems exercises, solved exactly and verified numerically."""

__version__ = "0.1.0"
