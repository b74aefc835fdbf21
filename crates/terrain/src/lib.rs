//! Digital elevation models (placeholder until the terrain work lands).
