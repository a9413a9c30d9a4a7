//! Plant and controller coupled in one RK4 integration (model.md 3.3).
