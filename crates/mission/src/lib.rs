//! Mission-file exports (being written).
