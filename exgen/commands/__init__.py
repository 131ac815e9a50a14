"""What the commands do: generate, validate, solve (exgen.cli parses their arguments)."""
