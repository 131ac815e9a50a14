"""The exact engine (SymPy): Routh arrays, stability sets, LTI algebra, gain design, disturbances."""
