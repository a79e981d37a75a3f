"""solver/materials."""
