//! FMI 2.0 Co-Simulation layer (the only module with unsafe code).
