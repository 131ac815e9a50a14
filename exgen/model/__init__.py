"""Plain data shared by every layer: the Variant and friends, user errors, memo tables."""
