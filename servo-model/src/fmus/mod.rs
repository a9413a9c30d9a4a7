//! The four FMU models of fmus.md. Each wraps the core into a [`Model`] with one variable
//! table. Nothing here knows FMI's C ABI.

use crate::dyn_model::DynModel;
use crate::model::{Known, MeKind, Model, ModelExchange, ModelInfo};
use crate::variables::{interface_guid, Value, VarMeta, VarType};
use std::fmt;
use std::sync::OnceLock;

/// A type-erased description of one FMU model, for the exporter and the tests.
#[derive(Debug, Clone)]
pub struct FmuDescriptor {
    pub info: ModelInfo,
    pub guid: String,
    pub variables: Vec<VarDescription>,
    /// The Model Exchange interface: states, derivatives, event indicators.
    pub me: MeDescription,
    /// [`Model::INPUT_DERIVATIVE_ORDER`] (`canInterpolateInputs` when > 0) and
    /// [`Model::OUTPUT_DERIVATIVE_ORDER`] (`maxOutputDerivativeOrder`).
    pub input_derivative_order: u32,
    pub output_derivative_order: u32,
    /// [`crate::model::ModelExchange::DIRECTIONAL_DERIVATIVES`]
    /// (`providesDirectionalDerivative` of both interfaces).
    pub directional_derivatives: bool,
    /// The array view of the rows and the structural parameters (FMI 3.0;
    /// [`crate::arrays`]). Value references are those of `variables`.
    pub arrays: crate::arrays::ArrayLayout,
}

impl FmuDescriptor {
    /// The value references of the independent variable and the event indicators, after
    /// every variable (FMI 3.0 lists them as variables).
    pub fn trailing_vrs(&self) -> crate::dyn_model::TrailingVrs {
        crate::dyn_model::TrailingVrs::of(self.variables.len(), self.me.event_indicators.len())
    }
}

/// The Model Exchange part of a model's description.
#[derive(Debug, Clone, Default)]
pub struct MeDescription {
    /// For state k (0-based): the value references of the state and of its derivative
    /// variable, the nominal value, and the derivative's direct dependencies (`None`: on
    /// every state and input).
    pub states: Vec<MeStateDescription>,
    /// What each event indicator is.
    pub event_indicators: Vec<&'static str>,
    /// For each output (by name): the states it depends on (`None`: all) and the inputs
    /// it follows in Model Exchange beyond those its row declares.
    pub outputs: Vec<MeOutputDependencies>,
}

/// An output's Model Exchange dependencies: its name, the states it reads (`None`: all),
/// the inputs it follows in Model Exchange beyond those its row declares.
pub type MeOutputDependencies = (&'static str, Option<Vec<usize>>, &'static [&'static str]);

/// One continuous state, as the XML sees it.
#[derive(Debug, Clone)]
pub struct MeStateDescription {
    pub state_vr: u32,
    pub derivative_vr: u32,
    pub nominal: f64,
    pub dependencies: Option<Vec<Known>>,
}

/// One variable as the XML sees it.
#[derive(Debug, Clone)]
pub struct VarDescription {
    pub vr: u32,
    pub meta: VarMeta,
    pub var_type: VarType,
    /// The start value (from `M::default()`), present iff FMI 2.0 requires one.
    pub start: Option<Value>,
}

/// The GUID of model `M` (derived from its interface; see [`interface_guid`]): the
/// variable table, then the Model Exchange rows (names, value references, kinds).
pub fn guid<M: Model + ModelExchange>() -> String {
    let me = M::me_variables();
    if me.is_empty() {
        return interface_guid(M::INFO.model_identifier, M::variables());
    }
    let mut id = String::from(M::INFO.model_identifier);
    let base = M::variables().len();
    for (k, v) in me.iter().enumerate() {
        use std::fmt::Write;
        let kind = match v.kind {
            MeKind::State { index, .. } => format!("s{index}"),
            MeKind::Derivative { index } => format!("d{index}"),
        };
        let _ = write!(id, "|{}:{}:{kind}", v.meta.name, base + k);
    }
    let _ = write_counts(&mut id, M::STATES, M::EVENT_INDICATORS);
    interface_guid(&id, M::variables())
}

fn write_counts(s: &mut String, states: usize, indicators: usize) -> std::fmt::Result {
    use std::fmt::Write;
    write!(s, "|states={states}|indicators={indicators}")
}

/// Describes model `M` from its variable table, its ME rows and its default instance.
pub fn describe<M: Model + ModelExchange>() -> FmuDescriptor {
    describe_model(&M::default())
}

/// Describes model `M` with the start values of `model`.
fn describe_model<M: Model + ModelExchange>(model: &M) -> FmuDescriptor {
    let mut variables: Vec<VarDescription> = M::variables()
        .iter()
        .enumerate()
        .map(|(vr, v)| VarDescription {
            vr: vr as u32,
            meta: v.meta,
            var_type: v.access.var_type(),
            start: v.has_start().then(|| v.value(model)),
        })
        .collect();
    let base = variables.len() as u32;
    let mut states = Vec::with_capacity(M::STATES);
    let me_rows = M::me_variables();
    for (k, v) in me_rows.iter().enumerate() {
        variables.push(VarDescription {
            vr: base + k as u32,
            meta: v.meta,
            var_type: VarType::Real,
            start: None,
        });
        if let MeKind::State { index, nominal } = v.kind {
            let derivative_vr = me_rows
                .iter()
                .position(|d| d.kind == MeKind::Derivative { index })
                .map_or(u32::MAX, |p| base + p as u32);
            states.push((
                index,
                MeStateDescription {
                    state_vr: base + k as u32,
                    derivative_vr,
                    nominal,
                    dependencies: M::me_derivative_dependencies(index),
                },
            ));
        }
    }
    states.sort_by_key(|(i, _)| *i);
    FmuDescriptor {
        info: M::INFO,
        guid: guid::<M>(),
        variables,
        input_derivative_order: M::INPUT_DERIVATIVE_ORDER,
        output_derivative_order: M::OUTPUT_DERIVATIVE_ORDER,
        directional_derivatives: M::DIRECTIONAL_DERIVATIVES,
        arrays: M::arrays().clone(),
        me: MeDescription {
            states: states.into_iter().map(|(_, s)| s).collect(),
            event_indicators: (0..M::EVENT_INDICATORS)
                .map(M::me_event_indicator_description)
                .collect(),
            outputs: if M::STATES == 0 {
                Vec::new()
            } else {
                M::variables()
                    .iter()
                    .filter(|v| v.meta.causality == crate::variables::Causality::Output)
                    .map(|v| {
                        let (s, i) = M::me_output_dependencies(v.meta.name);
                        (v.meta.name, s, i)
                    })
                    .collect()
            },
        },
    }
}

/// One entry of the model registry: how to describe and how to create a model. Its GUID
/// is computed on first use and stored (a registry lives in a `static`).
///
/// An entry describes the model's full interface: FMI 3.0 (whose structural grid sizes
/// the state vector) and, under the same GUID, FMI 2.0 with every weight slot as a state.
/// The FMI 2.0 archives of the models with networks are sized for one grid ([`sized`]):
/// [`ModelEntry::sized`] gives the entry of the archive for a grid.
pub struct ModelEntry {
    pub model_identifier: &'static str,
    guid: OnceLock<String>,
    compute_guid: fn() -> String,
    pub describe: fn() -> FmuDescriptor,
    pub create: fn() -> Box<dyn DynModel>,
    /// How to make this model's FMI 2.0 archives sized for a grid (models with networks).
    sizing: Option<Sizing>,
    /// The grid of a sized archive's entry ([`ModelEntry::sized`]).
    pub grid: Option<Grid>,
}

/// A network grid: centres per network input (net.grid1, net.grid2, net.grid3).
pub type Grid = [u32; 3];

/// The grid of the default configuration (one node per network, the paper's networks).
pub const DEFAULT_GRID: Grid = [1, 1, 1];

#[derive(Clone, Copy)]
struct Sizing {
    describe: fn(Grid, &str, &'static str) -> FmuDescriptor,
    create: fn(Grid) -> Box<dyn DynModel>,
    states: fn(Grid) -> usize,
}

impl ModelEntry {
    /// The model's GUID (computed once per entry).
    pub fn guid(&self) -> &str {
        self.guid.get_or_init(self.compute_guid)
    }

    /// A new instance of the model (a sized archive's: with its grid's start values).
    pub fn new_model(&self) -> Box<dyn DynModel> {
        match (self.grid, self.sizing) {
            (Some(g), Some(s)) => (s.create)(g),
            _ => (self.create)(),
        }
    }

    /// The description of this entry's FMI 2.0 archive: a sized archive's, or for a
    /// model with networks the default archive's (sized for [`DEFAULT_GRID`]); otherwise
    /// the model's.
    pub fn describe_sized(&'static self) -> FmuDescriptor {
        match (self.sizing, self.grid) {
            (Some(s), Some(g)) => (s.describe)(g, self.guid(), self.model_identifier),
            (Some(_), None) => self
                .sized(DEFAULT_GRID)
                .map_or_else(|| (self.describe)(), |e| e.describe_sized()),
            _ => (self.describe)(),
        }
    }

    /// Whether this model's FMI 2.0 archives are sized for a network grid.
    pub fn has_grid(&self) -> bool {
        self.sizing.is_some() && self.grid.is_none()
    }

    /// The entry of this model's FMI 2.0 archive sized for `grid` (1 <= each, product <=
    /// 256; `None` for a model without networks or a grid outside): model identifier
    /// `<id>` for [`DEFAULT_GRID`], else `<id>_<g1>x<g2>x<g3>`, and its own GUID. Entries
    /// are made once per grid and kept for the life of the process.
    pub fn sized(&'static self, grid: Grid) -> Option<&'static ModelEntry> {
        let s = self.sizing?;
        if self.grid.is_some() || !grid_ok(grid) {
            return None;
        }
        // (the entry made from, the sized entry)
        type Made = Vec<(&'static ModelEntry, &'static ModelEntry)>;
        static MADE: std::sync::Mutex<Made> = std::sync::Mutex::new(Vec::new());
        let mut made = MADE.lock().unwrap_or_else(|p| p.into_inner());
        if let Some((_, e)) = made
            .iter()
            .find(|(b, e)| e.grid == Some(grid) && std::ptr::eq(*b, self))
        {
            return Some(e);
        }
        let id: &'static str = if grid == DEFAULT_GRID {
            self.model_identifier
        } else {
            leak_str(format!(
                "{}_{}x{}x{}",
                self.model_identifier, grid[0], grid[1], grid[2]
            ))
        };
        let guid = sized_guid(self.guid(), id, grid, (s.states)(grid));
        let e: &'static ModelEntry = Box::leak(Box::new(ModelEntry {
            model_identifier: id,
            guid: OnceLock::from(guid),
            compute_guid: self.compute_guid,
            describe: self.describe,
            create: self.create,
            sizing: Some(s),
            grid: Some(grid),
        }));
        made.push((self, e));
        Some(e)
    }
}

fn leak_str(s: String) -> &'static str {
    Box::leak(s.into_boxed_str())
}

/// 1 <= each centre count and the node count at most [`crate::controller::MAX_NODES`].
pub fn grid_ok(g: Grid) -> bool {
    g.iter().all(|&c| c >= 1)
        && u64::from(g[0]) * u64::from(g[1]) * u64::from(g[2])
            <= crate::controller::MAX_NODES as u64
}

/// The GUID of a sized FMI 2.0 archive: the hash of the model's interface (its full GUID),
/// the archive's identifier, grid and state count, with the grid written into the last
/// nine hex digits (three per centre count), so that `fmi2Instantiate` finds the archive's
/// model from its GUID alone ([`find_in`]).
fn sized_guid(full_guid: &str, id: &str, grid: Grid, states: usize) -> String {
    let text = format!(
        "{full_guid}|{id}|grid={}x{}x{}|states={states}",
        grid[0], grid[1], grid[2]
    );
    let h = crate::variables::fnv1a128(&[text.as_bytes()]);
    let hex = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}{:03x}{:03x}{:03x}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..23],
        grid[0],
        grid[1],
        grid[2]
    )
}

/// The grid a sized archive's GUID carries ([`sized_guid`]).
fn grid_in_guid(guid: &str) -> Option<Grid> {
    let b = guid.as_bytes();
    if b.len() != 38 || b[0] != b'{' || b[37] != b'}' {
        return None;
    }
    let hex = |r: std::ops::Range<usize>| {
        std::str::from_utf8(&b[r])
            .ok()
            .and_then(|s| u32::from_str_radix(s, 16).ok())
    };
    Some([hex(28..31)?, hex(31..34)?, hex(34..37)?])
}

impl fmt::Debug for ModelEntry {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("ModelEntry")
            .field("model_identifier", &self.model_identifier)
            .finish_non_exhaustive()
    }
}

/// The registry entry of model `M`.
pub const fn entry<M: Model + ModelExchange>() -> ModelEntry {
    ModelEntry {
        model_identifier: M::INFO.model_identifier,
        guid: OnceLock::new(),
        compute_guid: guid::<M>,
        describe: describe::<M>,
        create: || Box::new(M::default()),
        sizing: None,
        grid: None,
    }
}

/// The registry entry of model `M` with networks, whose FMI 2.0 archives are sized for a
/// grid ([`ModelEntry::sized`]).
pub const fn entry_with_grid<M: Model + ModelExchange>() -> ModelEntry {
    ModelEntry {
        sizing: Some(Sizing {
            describe: describe_sized::<M>,
            create: |g| {
                let mut m = M::default();
                m.set_me_grid(g);
                Box::new(m)
            },
            states: |g| {
                let mut m = M::default();
                m.set_me_grid(g);
                DynModel::sized_state_segments(&m).len()
            },
        }),
        model_identifier: M::INFO.model_identifier,
        guid: OnceLock::new(),
        compute_guid: guid::<M>,
        describe: describe::<M>,
        create: || Box::new(M::default()),
        grid: None,
    }
}

/// The FMI 2.0 description of model `M`'s archive sized for `grid`: the model's with the
/// grid's start values, only the listed continuous states (and their derivatives) as
/// variables and states, dependencies renumbered to the listed states.
fn describe_sized<M: Model + ModelExchange>(
    grid: Grid,
    guid: &str,
    id: &'static str,
) -> FmuDescriptor {
    let mut m = M::default();
    m.set_me_grid(grid);
    let mut d = describe_model(&m);
    let seg = DynModel::sized_state_segments(&m);
    let mut listed = vec![None; M::STATES];
    for i in 0..seg.len() {
        if let Some(k) = seg.full_index(i) {
            listed[k] = Some(i);
        }
    }
    let base = M::variables().len() as u32;
    let me_rows = M::me_variables();
    d.variables.retain(|v| {
        let Some(row) = v.vr.checked_sub(base).and_then(|k| me_rows.get(k as usize)) else {
            return true;
        };
        match row.kind {
            MeKind::State { index, .. } | MeKind::Derivative { index } => listed[index].is_some(),
        }
    });
    let remap = |k: &usize| listed.get(*k).copied().flatten();
    d.me.states =
        d.me.states
            .iter()
            .enumerate()
            .filter(|(k, _)| listed[*k].is_some())
            .map(|(_, s)| {
                let mut s = s.clone();
                s.dependencies = s.dependencies.map(|list| {
                    list.into_iter()
                        .filter_map(|k| match k {
                            Known::State(j) => remap(&j).map(Known::State),
                            other => Some(other),
                        })
                        .collect()
                });
                s
            })
            .collect();
    for o in &mut d.me.outputs {
        if let Some(list) = &mut o.1 {
            *list = list.iter().filter_map(remap).collect();
        }
    }
    if grid != DEFAULT_GRID {
        d.info.model_identifier = id;
        d.info.model_name = leak_str(format!(
            "{} (FMI 2.0, network grid {} x {} x {})",
            d.info.model_name, grid[0], grid[1], grid[2]
        ));
    }
    d.guid = guid.to_owned();
    d
}

static REGISTRY: [ModelEntry; 4] = [
    entry::<HydraulicServo>(),
    entry_with_grid::<TvblfController>(),
    entry_with_grid::<ServoLoop>(),
    entry_with_grid::<PaperExample>(),
];

/// The one list of FMU models in this library (fmus.md). `fmi2Instantiate` looks models up
/// here by GUID; `build-fmu` packages each of them.
pub static MODELS: &[ModelEntry] = &REGISTRY;

/// The entry of `registry` whose GUID is `guid`: a model's (its full interface), or the
/// sized FMI 2.0 archive of one of [`MODELS`] whose GUID carries its grid.
pub fn find_in<'a>(registry: &'a [ModelEntry], guid: &str) -> Option<&'a ModelEntry> {
    if let Some(e) = registry.iter().find(|e| e.guid() == guid) {
        return Some(e);
    }
    let grid = grid_in_guid(guid)?;
    MODELS
        .iter()
        .filter(|m| registry.iter().any(|r| std::ptr::eq(r, *m)))
        .filter_map(|m| m.sized(grid))
        .find(|e| e.guid() == guid)
}

/// The entry of [`MODELS`] whose GUID is `guid`.
pub fn find_by_guid(guid: &str) -> Option<&'static ModelEntry> {
    find_in(MODELS, guid)
}

pub mod docs;
pub mod hydraulic_servo;
pub mod loops;
pub mod me;
pub mod rows;
pub mod tvblf_controller;

pub use hydraulic_servo::HydraulicServo;
pub use loops::{PaperExample, ServoLoop};
pub use tvblf_controller::TvblfController;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_guid_is_computed_once_per_entry() {
        // regression (issue 15, defect 4): the GUID used to be re-hashed on every use
        for e in MODELS {
            let first = e.guid().as_ptr();
            let found = find_by_guid(e.guid()).expect("registered");
            assert!(std::ptr::eq(found, e), "{}", e.model_identifier);
            assert_eq!(found.guid().as_ptr(), first, "{}", e.model_identifier);
            assert_eq!(e.guid(), (e.describe)().guid);
        }
    }
}
