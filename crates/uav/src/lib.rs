//! UAV path-planning model (being written).
