//! Builders for variable-table rows, and the parameter groups shared by several FMUs
//! (plant parameters in `HydraulicServo` and `ServoLoop`, controller parameters in
//! `TvblfController` and `ServoLoop`): each group is written once, generic over the model
//! through a small accessor trait.

use crate::controller::{BasisKind, ControllerParams, GMode, ReferenceMode};
use crate::plant::{PlantParams, PlantVariant};
use crate::variables::{
    Access, BaseType, Causality, Dependencies, Initial, VarMeta, Variability, Variable,
};

/// A fixed parameter of any base type (Real, Integer, Boolean: the type of `get`).
pub fn param<M, T: BaseType>(
    name: &'static str,
    description: &'static str,
    unit: Option<&'static str>,
    get: fn(&M) -> T,
    set: fn(&mut M, T),
) -> Variable<M> {
    Variable {
        meta: VarMeta {
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            unit,
            ..VarMeta::new(name, description)
        },
        access: T::access(get, Some(set)),
    }
}

/// A continuous Real input.
pub fn input<M>(
    name: &'static str,
    description: &'static str,
    unit: Option<&'static str>,
    get: fn(&M) -> f64,
    set: fn(&mut M, f64),
) -> Variable<M> {
    Variable {
        meta: VarMeta {
            causality: Causality::Input,
            variability: Variability::Continuous,
            unit,
            ..VarMeta::new(name, description)
        },
        access: Access::Real {
            get,
            set: Some(set),
        },
    }
}

/// A continuous Real output with its direct dependencies on inputs.
pub fn output<M>(
    name: &'static str,
    description: &'static str,
    unit: Option<&'static str>,
    dependencies: Dependencies,
    get: fn(&M) -> f64,
) -> Variable<M> {
    Variable {
        meta: VarMeta {
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            unit,
            dependencies,
            ..VarMeta::new(name, description)
        },
        access: Access::Real { get, set: None },
    }
}

/// A discrete Boolean output.
pub fn bool_output<M>(
    name: &'static str,
    description: &'static str,
    dependencies: Dependencies,
    get: fn(&M) -> bool,
) -> Variable<M> {
    Variable {
        meta: VarMeta {
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: Some(Initial::Calculated),
            dependencies,
            ..VarMeta::new(name, description)
        },
        access: Access::Boolean { get, set: None },
    }
}

impl<M> Variable<M> {
    /// Sets the `min` attribute.
    pub fn min(mut self, v: f64) -> Self {
        self.meta.min = Some(v);
        self
    }
    /// Sets the `max` attribute.
    pub fn max(mut self, v: f64) -> Self {
        self.meta.max = Some(v);
        self
    }
    /// Sets the declared range `[lo, hi]` (the XML's `min` and `max`; enforced by
    /// [`crate::variables::check_range`] at Set, at initialization and on state loading).
    pub fn range(self, lo: f64, hi: f64) -> Self {
        self.min(lo).max(hi)
    }
    /// Sets the display unit.
    pub fn display(mut self, unit: &'static str) -> Self {
        self.meta.display_unit = Some(unit);
        self
    }
    /// Makes a parameter tunable (settable between steps).
    pub fn tunable(mut self) -> Self {
        self.meta.variability = Variability::Tunable;
        self
    }
}

/// Access to the plant parameters and state start values of a model.
pub trait HasPlant {
    fn plant(&self) -> &PlantParams;
    fn plant_mut(&mut self) -> &mut PlantParams;
    /// Start values (x, v, P1, P2) of the plant states, by index 0..4.
    fn plant_start(&self, i: usize) -> f64;
    fn set_plant_start(&mut self, i: usize, v: f64);
}

/// Treats 0 as "no limit" for optional bounds that the XML cannot carry as +inf.
pub fn zero_is_inf(v: f64) -> f64 {
    if v == 0.0 {
        f64::INFINITY
    } else {
        v
    }
}

/// Inverse of [`zero_is_inf`] for display.
pub fn inf_is_zero(v: f64) -> f64 {
    if v.is_infinite() {
        0.0
    } else {
        v
    }
}

/// Plant parameters (model.md section 1) and state start values, for two-chamber/lumped plants.
pub fn plant_rows<M: HasPlant>() -> Vec<Variable<M>> {
    let pa = Some("Pa");
    vec![
        param(
            "plant.lumped",
            "false: two-chamber pressures P1, P2 [M5] with the four-edge valve [M2]; \
             true: lumped load pressure PL [M4] with the load-flow valve [M3]", None,
            |s: &M| s.plant().variant == PlantVariant::Lumped,
            |s, v| {
                s.plant_mut().variant = if v {
                    PlantVariant::Lumped
                } else {
                    PlantVariant::TwoChamber
                }
            },
        ),
        param("load.m", "Moving mass m [M1]", Some("kg"), |s: &M| s.plant().m, |s, v| s.plant_mut().m = v).range(1e-3, 1e5),
        param("load.b", "Viscous friction coefficient b (the paper's rho) [M1]", Some("N.s/m"), |s: &M| s.plant().b, |s, v| s.plant_mut().b = v).range(0.0, 1e7),
        param("cylinder.A", "Piston area A [M1], [M5]", Some("m2"), |s: &M| s.plant().area, |s, v| s.plant_mut().area = v).range(1e-6, 1.0),
        param("cylinder.V01", "Dead volume of chamber 1 at x = 0, V1 = V01 + A x [M5]", Some("m3"), |s: &M| s.plant().v01, |s, v| s.plant_mut().v01 = v).range(1e-9, 1.0),
        param("cylinder.V02", "Dead volume of chamber 2 at x = 0, V2 = V02 - A x [M5]", Some("m3"), |s: &M| s.plant().v02, |s, v| s.plant_mut().v02 = v).range(1e-9, 1.0),
        param("cylinder.Cm", "Internal leakage coefficient Cm [M4], [M5]", Some("m5/(N.s)"), |s: &M| s.plant().cm, |s, v| s.plant_mut().cm = v).range(0.0, 1e-10),
        param("cylinder.stroke", "Half stroke: |x| must stay below it and keep V1, V2 > 0 (model.md 1.3)", Some("m"), |s: &M| s.plant().stroke, |s, v| s.plant_mut().stroke = v).range(1e-4, 10.0).display("mm"),
        param("oil.Bv", "Effective bulk modulus Bv [M4], [M5]", pa, |s: &M| s.plant().bv, |s, v| s.plant_mut().bv = v).range(1e7, 1e10).display("MPa"),
        param("supply.Ps", "Supply pressure Ps [M2]", pa, |s: &M| s.plant().ps, |s, v| s.plant_mut().ps = v).range(1e5, 1e9).display("bar"),
        param("supply.Pr", "Return (tank) pressure Pr [M2]", pa, |s: &M| s.plant().pr, |s, v| s.plant_mut().pr = v).range(0.0, 1e9).display("bar"),
        param("valve.Kf", "Valve flow gain Kf = kf ks [M2]", Some("m3/(s.V.Pa0.5)"), |s: &M| s.plant().kf, |s, v| s.plant_mut().kf = v).range(1e-13, 1e-5),
        param("valve.u_max", "Command saturation |u| <= u_max (model.md 1.2); 0 = no saturation", Some("V"), |s: &M| inf_is_zero(s.plant().u_max), |s, v| s.plant_mut().u_max = zero_is_inf(v)).range(0.0, 1e3),
        param("valve.tau", "Spool time constant tau_v of the first-order spool lag (model.md 1.2); 0 = static spool", Some("s"), |s: &M| s.plant().tau_v, |s, v| s.plant_mut().tau_v = v).range(0.0, 10.0),
        param("x_start", "Initial piston position x(0)", Some("m"), |s: &M| s.plant_start(0), |s, v| s.set_plant_start(0, v)).range(-10.0, 10.0).display("mm"),
        param("v_start", "Initial piston velocity x'(0)", Some("m/s"), |s: &M| s.plant_start(1), |s, v| s.set_plant_start(1, v)).range(-100.0, 100.0).display("mm/s"),
        param("P1_start", "Initial chamber 1 pressure P1(0) (lumped: PL(0) = P1(0) - P2(0))", pa, |s: &M| s.plant_start(2), |s, v| s.set_plant_start(2, v)).range(0.0, 1e9).display("bar"),
        param("P2_start", "Initial chamber 2 pressure P2(0)", pa, |s: &M| s.plant_start(3), |s, v| s.set_plant_start(3, v)).range(0.0, 1e9).display("bar"),
    ]
}

/// Access to the controller parameters of a model.
pub trait HasController {
    fn ctrl(&self) -> &ControllerParams;
    fn ctrl_mut(&mut self) -> &mut ControllerParams;
}

fn supply_ps(c: &ControllerParams) -> f64 {
    match c.g {
        GMode::Pressure { ps, .. } => ps,
        GMode::Constant(_) => f64::NAN,
    }
}
fn g_floor(c: &ControllerParams) -> f64 {
    match c.g {
        GMode::Pressure { floor, .. } => floor,
        GMode::Constant(_) => f64::NAN,
    }
}

macro_rules! indexed {
    ($name:literal, $desc:literal, $unit:expr, $field:ident [$i:literal]) => {
        param(
            $name,
            $desc,
            $unit,
            |s: &M| s.ctrl().$field[$i],
            |s, v| s.ctrl_mut().$field[$i] = v,
        )
    };
}

/// Largest |position| [m], |velocity| [m/s] and |acceleration| [m/s2] any length-valued
/// controller parameter may take (constraints, barrier offsets, reference amplitude, network
/// input scales; docs/fmus.md, "Parameter ranges").
pub const STATE_MAX_SI: [f64; 3] = [10.0, 100.0, 1e5];
/// Largest frequency of the reference and of the constraints [rad/s].
pub const W_MAX: f64 = 1e3;
/// Largest |W| of an initial weight, a projection bound or the W3 floor.
pub const W_LIMIT: f64 = 1e9;
/// Largest |w_amp| of the flow modelling error [m3/s] (600 L/min) of the SI models.
pub const W_AMP_MAX_SI: f64 = 1e-2;
/// Largest |w_amp| of PaperExample, whose w enters the mm-scaled state-space plant [M6]
/// (paper: w_amp = 1).
pub const W_AMP_MAX_PAPER: f64 = 1e3;
/// Smallest and largest internal solver step [s]: the largest keeps RK4 meaningful for a
/// hydraulic servo, the smallest lets a 1 s communication step stay within the FMI layer's
/// budget of [`crate::fmi2::instance::MAX_INTERNAL_STEPS`] internal steps per call.
pub const SOLVER_STEP_RANGE: (f64, f64) = (1e-7, 0.1);

/// The internal solver step row (`solver.step`) of every FMU.
pub fn solver_step<M>(
    description: &'static str,
    get: fn(&M) -> f64,
    set: fn(&mut M, f64),
) -> Variable<M> {
    let (lo, hi) = SOLVER_STEP_RANGE;
    param("solver.step", description, Some("s"), get, set).range(lo, hi)
}

/// Controller parameters (model.md 2-3); `length` are the units of x1, x2, x3 (SI or mm:
/// the length-valued ranges scale with them).
pub fn controller_rows<M: HasController>(length: [&'static str; 3]) -> Vec<Variable<M>> {
    let k = if length[0] == "mm" { 1e3 } else { 1.0 };
    let [x_max, v_max, a_max] = STATE_MAX_SI.map(|m| m * k);
    let [l0, l1, l2] = length.map(Some);
    vec![
        param(
            "reference.external",
            "false: built-in reference yd [M7]; true: yd and its derivatives from the inputs yd, yd_d, yd_dd, yd_ddd", None,
            |s: &M| s.ctrl().reference == ReferenceMode::External,
            |s, v| s.ctrl_mut().reference = if v { ReferenceMode::External } else { ReferenceMode::Builtin },
        ),
        param("reference.Ad", "Amplitude Ad of the built-in reference yd = Ad atan(sin(wd t))(1 - e^-t) [M7]", l0, |s: &M| s.ctrl().ad, |s, v| s.ctrl_mut().ad = v).range(-x_max, x_max),
        param("reference.wd", "Frequency wd of the built-in reference [M7]", Some("rad/s"), |s: &M| s.ctrl().wd, |s, v| s.ctrl_mut().wd = v).range(0.0, W_MAX),
        indexed!("constraint.c1", "Centre c1 of the position constraint k_b1 = c1 + a1 sin(w_k t) [M8]", l0, kb_c[0]).range(1e-6 * k, x_max),
        indexed!("constraint.c2", "Centre c2 of the velocity constraint k_b2 [M8]", l1, kb_c[1]).range(1e-6 * k, v_max),
        indexed!("constraint.c3", "Centre c3 of the acceleration constraint k_b3 [M8]", l2, kb_c[2]).range(1e-6 * k, a_max),
        indexed!("constraint.a1", "Amplitude a1 of k_b1 [M8]", l0, kb_a[0]).range(-x_max, x_max),
        indexed!("constraint.a2", "Amplitude a2 of k_b2 [M8]", l1, kb_a[1]).range(-v_max, v_max),
        indexed!("constraint.a3", "Amplitude a3 of k_b3 [M8]", l2, kb_a[2]).range(-a_max, a_max),
        param("constraint.w", "Frequency w_k of the constraints [M8]", Some("rad/s"), |s: &M| s.ctrl().kb_w, |s, v| s.ctrl_mut().kb_w = v).range(0.0, W_MAX),
        indexed!("constraint.D1", "Offset D1 of the error barrier k_a1 = k_b1 - D1 [M9]", l0, d[0]).range(0.0, x_max),
        indexed!("constraint.D2", "Offset D2 of the error barrier k_a2 = k_b2 - D2 [M9]", l1, d[1]).range(0.0, v_max),
        indexed!("constraint.D3", "Offset D3 of the error barrier k_a3 = k_b3 - D3 [M9]", l2, d[2]).range(0.0, a_max),
        indexed!("gain.gamma1", "Constant gain gamma1 of beta1 = gamma1 + gbar1 (20), [M10]", Some("1/s"), gamma[0]).range(1e-3, 1e5),
        indexed!("gain.gamma2", "Constant gain gamma2 (20), [M11]", Some("1/s"), gamma[1]).range(1e-3, 1e5),
        indexed!("gain.gamma3", "Constant gain gamma3 (20), [M13]", Some("1/s"), gamma[2]).range(1e-3, 1e5),
        indexed!("gain.delta1", "delta1 of gbar1 = sqrt(r1^2 + delta1) (20)", Some("1/s2"), delta[0]).range(1e-6, 1e6),
        indexed!("gain.delta2", "delta2 of gbar2 (20)", Some("1/s2"), delta[1]).range(1e-6, 1e6),
        indexed!("gain.delta3", "delta3 of gbar3 (20)", Some("1/s2"), delta[2]).range(1e-6, 1e6),
        indexed!("adapt.Theta1", "Adaptation gain Theta1 of W1 [M14]", None, theta[0]).range(0.0, 1e6),
        indexed!("adapt.Theta2", "Adaptation gain Theta2 of W2 [M14]", None, theta[1]).range(0.0, 1e6),
        indexed!("adapt.Theta3", "Adaptation gain Theta3 of W3 [M14]", None, theta[2]).range(0.0, 1e6),
        indexed!("adapt.sigma1", "sigma-modification sigma1 [M14]", Some("1/s"), sigma[0]).range(0.0, 1e3),
        indexed!("adapt.sigma2", "sigma-modification sigma2 [M14]", Some("1/s"), sigma[1]).range(0.0, 1e3),
        indexed!("adapt.sigma3", "sigma-modification sigma3 [M14]", Some("1/s"), sigma[2]).range(0.0, 1e3),
        param("adapt.M1", "Norm projection bound M of W1 (model.md 3.3); 0 = no projection", None, |s: &M| inf_is_zero(s.ctrl().w_norm_max[0]), |s, v| s.ctrl_mut().w_norm_max[0] = zero_is_inf(v)).range(0.0, W_LIMIT),
        param("adapt.M2", "Norm projection bound M of W2 (model.md 3.3); 0 = no projection", None, |s: &M| inf_is_zero(s.ctrl().w_norm_max[1]), |s, v| s.ctrl_mut().w_norm_max[1] = zero_is_inf(v)).range(0.0, W_LIMIT),
        param("adapt.mf3", "Floor m_f3 of every W3 component (model.md 3.3, Remark 4)", None, |s: &M| s.ctrl().m_f3, |s, v| s.ctrl_mut().m_f3 = v).range(0.0, W_LIMIT),
        indexed!("adapt.W1_start", "Initial weight W1(0) of every node of network 1 (estimates f1 of [M6])", None, w0[0]).range(-W_LIMIT, W_LIMIT),
        indexed!("adapt.W2_start", "Initial weight W2(0) of every node of network 2 (estimates f2 of [M6])", None, w0[1]).range(-W_LIMIT, W_LIMIT),
        indexed!("adapt.W3_start", "Initial weight W3(0) of every node of network 3 (estimates f3 of [M6])", None, w0[2]).range(0.0, W_LIMIT),
        param(
            "net.gaussian",
            "false: one node with a constant basis value per network (the paper's); true: Gaussian RBF nodes on a grid (model.md 3.2)", None,
            |s: &M| s.ctrl().net.kind == BasisKind::Gaussian,
            |s, v| s.ctrl_mut().net.kind = if v { BasisKind::Gaussian } else { BasisKind::Constant },
        ),
        param("net.grid1", "Gaussian centres along X1 = x1/net.scale_x1 (nodes = grid1 grid2 grid3 <= 256)", None, |s: &M| s.ctrl().net.grid[0] as i32, |s, v| s.ctrl_mut().net.grid[0] = v.max(0) as usize).range(1.0, 256.0),
        param("net.grid2", "Gaussian centres along X2 = x2/net.scale_x2", None, |s: &M| s.ctrl().net.grid[1] as i32, |s, v| s.ctrl_mut().net.grid[1] = v.max(0) as usize).range(1.0, 256.0),
        param("net.grid3", "Gaussian centres along X3 = x3/net.scale_x3", None, |s: &M| s.ctrl().net.grid[2] as i32, |s, v| s.ctrl_mut().net.grid[2] = v.max(0) as usize).range(1.0, 256.0),
        param("net.scale_x1", "Normalisation of the network input X1 = x1/scale_x1; 0 removes x1 from X", l0, |s: &M| inf_is_zero(s.ctrl().net.input_scale[0]), |s, v| s.ctrl_mut().net.input_scale[0] = zero_is_inf(v)).range(0.0, x_max),
        param("net.scale_x2", "Normalisation of X2 = x2/scale_x2; 0 removes x2 from X", l1, |s: &M| inf_is_zero(s.ctrl().net.input_scale[1]), |s, v| s.ctrl_mut().net.input_scale[1] = zero_is_inf(v)).range(0.0, v_max),
        param("net.scale_x3", "Normalisation of X3 = x3/scale_x3; 0 removes x3 from X", l2, |s: &M| inf_is_zero(s.ctrl().net.input_scale[2]), |s, v| s.ctrl_mut().net.input_scale[2] = zero_is_inf(v)).range(0.0, a_max),
        param("net.span", "Centres spread over [-span, span] in each normalised input", None, |s: &M| s.ctrl().net.span, |s, v| s.ctrl_mut().net.span = v).range(1e-3, 1e3),
        param("net.width", "Gaussian width eta (normalised units) (12)-(13)", None, |s: &M| s.ctrl().net.width, |s, v| s.ctrl_mut().net.width = v).range(1e-3, 1e3),
        param("net.normalized", "Normalise the Gaussians to a partition of unity", None, |s: &M| s.ctrl().net.normalized, |s, v| s.ctrl_mut().net.normalized = v),
        param("net.Phi1", "Basis amplitude of network 1: Phi1 = Phi1 phi(X) (paper: constant 0.2)", None, |s: &M| s.ctrl().net.scale[0], |s, v| s.ctrl_mut().net.scale[0] = v).range(1e-6, 1e3),
        param("net.Phi2", "Basis amplitude of network 2 (paper: 0.4)", None, |s: &M| s.ctrl().net.scale[1], |s, v| s.ctrl_mut().net.scale[1] = v).range(1e-6, 1e3),
        param("net.Phi3", "Basis amplitude of network 3 (paper: 0.06)", None, |s: &M| s.ctrl().net.scale[2], |s, v| s.ctrl_mut().net.scale[2] = v).range(1e-6, 1e3),
        param("command.u_max", "Saturation of the controller's command |u| <= u_max; 0 = none", Some("V"), |s: &M| inf_is_zero(s.ctrl().u_max), |s, v| s.ctrl_mut().u_max = zero_is_inf(v)).range(0.0, 1e3),
    ]
}

/// The pressure-based g of [M13]: g = sqrt(max(Ps - sgn(u) PL, floor Ps)/2).
pub fn g_pressure_rows<M: HasController>() -> Vec<Variable<M>> {
    vec![
        param(
            "g.Ps",
            "Supply pressure Ps the controller assumes in g = sqrt(max(Ps - sgn(u) PL, floor Ps)/2) [M6], [M13]",
            Some("Pa"),
            |s: &M| supply_ps(s.ctrl()),
            |s, v| {
                if let GMode::Pressure { ps, .. } = &mut s.ctrl_mut().g {
                    *ps = v
                }
            },
        )
        .range(1e5, 1e9)
        .display("bar"),
        param(
            "g.floor",
            "Lower bound of the pressure drop in g as a fraction of Ps (keeps g > 0)",
            None,
            |s: &M| g_floor(s.ctrl()),
            |s, v| {
                if let GMode::Pressure { floor, .. } = &mut s.ctrl_mut().g {
                    *floor = v
                }
            },
        )
        .range(1e-6, 1.0),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmus::{HydraulicServo, TvblfController};
    use crate::model::{Model, ModelError};

    fn names<M: Model>() -> Vec<&'static str> {
        M::variables().iter().map(|v| v.meta.name).collect()
    }

    /// Every parameter name a validation reports is a variable of the FMU (one name per
    /// parameter: the core validates under the FMI names).
    #[test]
    fn validation_names_are_variables() {
        use crate::controller::NODES;
        let plant = names::<HydraulicServo>();
        let ctrl = names::<TvblfController>();
        for name in NODES.split('*') {
            assert!(ctrl.contains(&name), "{name}");
        }
        let mut p = HydraulicServo::default();
        type Edit = fn(&mut HydraulicServo);
        let cases: [(Edit, &str); 3] = [
            (|p| p.plant.tau_v = -1.0, "valve.tau"),
            (|p| p.plant.bv = 0.0, "oil.Bv"),
            (|p| p.plant.stroke = 1.0, "cylinder.stroke"),
        ];
        for (edit, name) in cases {
            let mut q = p.clone();
            edit(&mut q);
            match Model::validate(&q) {
                Err(ModelError::InvalidParameter { name: n, .. }) => {
                    assert_eq!(n, name);
                    assert!(plant.contains(&n), "{n}");
                }
                Err(ModelError::InvalidCombination { names, .. }) => {
                    assert!(names.contains(&name), "{name}: {names:?}");
                    for n in names {
                        assert!(plant.contains(n), "{n}");
                    }
                }
                other => panic!("{name}: {other:?}"),
            }
        }
        p.plant.m = 1.0;
        Model::validate(&p).unwrap();
    }

    #[test]
    fn the_node_count_is_reported_as_the_product_of_the_grids() {
        // regression (issue 15, item 10): it used to be reported as net.grid1
        let mut c = TvblfController::default();
        c.ctrl.net.kind = BasisKind::Gaussian;
        c.ctrl.net.grid = [16, 16, 2];
        let e = Model::validate(&c).unwrap_err().to_string();
        assert!(e.contains("net.grid1*net.grid2*net.grid3 = 5.12e2"), "{e}");
    }

    #[test]
    fn validation_errors_name_the_fmi_variable() {
        let mut p = HydraulicServo::default();
        p.plant.m = 0.0;
        let e = Model::validate(&p).unwrap_err().to_string();
        assert!(e.contains("load.m = 0"), "{e}");
        let mut c = TvblfController::default();
        c.ctrl.gamma[1] = -1.0;
        let e = Model::validate(&c).unwrap_err().to_string();
        assert!(e.contains("gain.gamma2 = -1"), "{e}");
        c.ctrl.gamma[1] = 20.0;
        c.ctrl.u_max = -2.0;
        let e = Model::validate(&c).unwrap_err().to_string();
        assert!(e.contains("command.u_max"), "{e}");
    }
}
