//! Signals shared by the plant and the controller. Neither of them owns these types, so
//! plant and controller never import each other; the closed loop and the FMUs connect them.

use serde::{Deserialize, Serialize};

/// What the controller measures of the plant (model.md 3: x1, x2, x3 and PL).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
/// (`T`: [`crate::dual::Real`], f64 or dual numbers for derivatives.)
pub struct Measurement<T = f64> {
    pub x1: T,
    pub x2: T,
    pub x3: T,
    /// Load pressure PL [Pa] (used by g of [M6]/[M13] in the physical preset).
    pub pl: T,
}
