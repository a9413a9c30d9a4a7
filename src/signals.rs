//! Signals shared by the plant and the controller. Neither of them owns these types, so
//! plant and controller never import each other; the closed loop and the FMUs connect them.

use serde::{Deserialize, Serialize};

/// What the controller measures of the plant (model.md 3: x1, x2, x3 and PL).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Measurement {
    pub x1: f64,
    pub x2: f64,
    pub x3: f64,
    /// Load pressure PL [Pa] (used by g of [M6]/[M13] in the physical preset).
    pub pl: f64,
}
