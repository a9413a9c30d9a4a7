//! How a model's arrays ([`crate::arrays`]) sit on its rows: the layout resolved from the
//! row names of a model's specs, the current array sizes from its structural parameters,
//! and the continuous states an array view lists. (The layout itself is plain data in
//! `arrays`, which the `Model` traits name; this reads models, so it sits above them.)

use crate::arrays::{ArrayLayout, ArraySpec, ArrayVar, Extent, SpecSize, StateSegments};
use crate::dyn_model::DynModel;
use crate::model::{MeKind, MeVariable, Model};
use crate::variables::Variable;

impl ArrayLayout {
    /// The layout of a model from its specs: row names resolved in the variable table,
    /// then among the Model Exchange rows (value references after the table). Panics on a
    /// name that is not a row or on overlapping arrays: a programming error the unit tests
    /// of every model catch.
    pub fn resolve<M: Model>(
        me_rows: &[MeVariable],
        structural: &[&'static str],
        specs: &[ArraySpec],
    ) -> ArrayLayout {
        let table = M::variables();
        let vr_of = |name: &str| -> u32 {
            row_index(table, name)
                .or_else(|| {
                    me_rows
                        .iter()
                        .position(|r| r.meta.name == name)
                        .map(|k| table.len() + k)
                })
                .unwrap_or_else(|| {
                    panic!(
                        "array layout of {}: no row {name:?}",
                        M::INFO.model_identifier
                    )
                }) as u32
        };
        let structural: Vec<u32> = structural.iter().map(|n| vr_of(n)).collect();
        let mut arrays: Vec<ArrayVar> = specs
            .iter()
            .map(|s| {
                let (extent, capacity) = match s.size {
                    SpecSize::Fixed(n) => (Extent::Fixed(n), n),
                    SpecSize::Structural { dims, capacity } => {
                        (Extent::Structural(dims.map(&vr_of)), capacity)
                    }
                };
                ArrayVar {
                    vr: vr_of(s.first),
                    name: s.name,
                    description: s.description,
                    extent,
                    capacity,
                }
            })
            .collect();
        arrays.sort_by_key(|a| a.vr);
        for w in arrays.windows(2) {
            assert!(
                w[0].vr + w[0].capacity <= w[1].vr,
                "array layout of {}: {} overlaps {}",
                M::INFO.model_identifier,
                w[0].name,
                w[1].name
            );
        }
        ArrayLayout { structural, arrays }
    }

    /// The product of the current values of an array's structural parameters (saturating;
    /// a value below 1 counts as 0), before any cap: what the configuration asks for.
    pub fn requested_len(&self, a: &ArrayVar, m: &dyn DynModel) -> u64 {
        match a.extent {
            Extent::Fixed(n) => u64::from(n),
            Extent::Structural(dims) => dims.iter().fold(1u64, |p, &d| {
                let v = m.get_integer(d).unwrap_or(0).max(0) as u64;
                p.saturating_mul(v)
            }),
        }
    }

    /// The current number of elements of an array (the requested size, at most its
    /// capacity: a configuration beyond it is refused when Configuration Mode is left).
    pub fn len(&self, a: &ArrayVar, m: &dyn DynModel) -> u32 {
        self.requested_len(a, m).min(u64::from(a.capacity)) as u32
    }

    /// The continuous states an array view lists: the full state vector's index ranges
    /// (start, count), in order. Arrays over state rows contribute their current elements,
    /// every other state is listed. `table_len` is the number of table rows (the first
    /// Model Exchange row's value reference).
    pub fn state_segments(&self, m: &dyn DynModel, table_len: usize) -> StateSegments {
        self.segments_by(m, table_len, |a| self.len(a, m))
    }

    /// The continuous states of an FMI 2.0 archive sized for `nodes` nodes per network
    /// ([`crate::fmus::sized`]): as [`ArrayLayout::state_segments`], but every array over
    /// state rows contributes its first `nodes` elements whatever the current grid.
    pub fn sized_state_segments(
        &self,
        m: &dyn DynModel,
        table_len: usize,
        nodes: u32,
    ) -> StateSegments {
        self.segments_by(m, table_len, |a| nodes.min(a.capacity))
    }

    fn segments_by(
        &self,
        m: &dyn DynModel,
        table_len: usize,
        len: impl Fn(&ArrayVar) -> u32,
    ) -> StateSegments {
        let n = m.me_sizes().0;
        let rows = m.me_variables();
        let mut seg = StateSegments::default();
        let mut cursor = 0usize;
        for a in &self.arrays {
            let Some(k) = (a.vr as usize).checked_sub(table_len) else {
                continue;
            };
            let Some(MeKind::State { index, .. }) = rows.get(k).map(|r| r.kind) else {
                continue;
            };
            if index < cursor {
                continue;
            }
            seg.push(cursor, index - cursor);
            seg.push(index, len(a) as usize);
            cursor = index + a.capacity as usize;
        }
        seg.push(cursor, n.saturating_sub(cursor));
        seg
    }
}

fn row_index<M>(table: &[Variable<M>], name: &str) -> Option<usize> {
    table.iter().position(|v| v.meta.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arrays::STRUCTURAL_RANGE;
    use crate::fmus::{HydraulicServo, PaperExample, ServoLoop, TvblfController};
    use crate::model::ModelExchange;
    use crate::variables::VarType;

    /// Every model's layout resolves (no panic), its arrays' elements are rows of one type,
    /// unit and causality, and the structural parameters are Integer parameters whose
    /// default product is the default array size.
    fn check_layout<M: Model + ModelExchange>(expect_arrays: usize) {
        let l = M::arrays();
        assert_eq!(
            l.arrays.len(),
            expect_arrays,
            "{}",
            M::INFO.model_identifier
        );
        let m = M::default();
        let dm: &dyn DynModel = &m;
        for &s in &l.structural {
            let (meta, ty) = dm.variable(s).unwrap();
            assert_eq!(ty, VarType::Integer, "{}", meta.name);
            assert!(dm.get_integer(s).unwrap() >= STRUCTURAL_RANGE.0);
        }
        for a in &l.arrays {
            let (m0, t0) = dm.variable(a.vr).unwrap();
            for k in 1..a.capacity {
                let (mk, tk) = dm
                    .variable(a.vr + k)
                    .unwrap_or_else(|| panic!("{} [{k}]", a.name));
                assert_eq!(
                    (tk, mk.unit, mk.causality, mk.variability),
                    (t0, m0.unit, m0.causality, m0.variability),
                    "{} [{k}]",
                    a.name
                );
            }
            assert_eq!(l.array(a.vr), Some(a));
            assert_eq!(l.inner_element(a.vr), None);
            if a.capacity > 1 {
                assert_eq!(
                    l.inner_element(a.vr + 1).map(|(b, k)| (b.vr, k)),
                    Some((a.vr, 1))
                );
            }
            assert!(l.len(a, dm) >= 1, "{}", a.name);
        }
    }

    #[test]
    fn every_model_has_a_consistent_layout() {
        check_layout::<HydraulicServo>(0);
        check_layout::<TvblfController>(11);
        check_layout::<ServoLoop>(11);
        check_layout::<PaperExample>(11);
    }

    /// The default configuration (constant basis, grid 1 x 1 x 1) lists the paper's three
    /// weights; a 3 x 3 x 1 grid nine per network, after the plant's five states.
    #[test]
    fn state_segments_follow_the_grid() {
        let mut m = ServoLoop::default();
        let table = <ServoLoop as Model>::variables().len();
        let l = <ServoLoop as ModelExchange>::arrays();
        let seg = l.state_segments(&m, table);
        assert_eq!(
            seg.ranges().collect::<Vec<_>>(),
            vec![(0, 6), (261, 1), (517, 1)]
        );
        let dm: &mut dyn DynModel = &mut m;
        dm.set_integer(l.structural[0], 3).unwrap();
        dm.set_integer(l.structural[1], 3).unwrap();
        let seg = l.state_segments(dm, table);
        assert_eq!(seg.len(), 5 + 27);
        assert_eq!(seg.full_index(5 + 9), Some(5 + 256));
        let c = TvblfController::default();
        let seg = <TvblfController as ModelExchange>::arrays()
            .state_segments(&c, <TvblfController as Model>::variables().len());
        assert_eq!(
            seg.ranges().collect::<Vec<_>>(),
            vec![(0, 1), (256, 1), (512, 1)]
        );
    }

    #[test]
    fn segments_merge_and_map() {
        let mut s = StateSegments::default();
        s.push(0, 5);
        s.push(5, 2);
        s.push(261, 2);
        s.push(300, 0);
        assert_eq!(s.ranges().collect::<Vec<_>>(), vec![(0, 7), (261, 2)]);
        assert_eq!(s.len(), 9);
        assert_eq!(s.full_index(6), Some(6));
        assert_eq!(s.full_index(7), Some(261));
        assert_eq!(s.full_index(9), None);
        let full: Vec<f64> = (0..300).map(f64::from).collect();
        let mut l = [0.0; 9];
        s.gather(&full, &mut l);
        assert_eq!(l, [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 261.0, 262.0]);
        let mut back = vec![-1.0; 300];
        s.scatter(&l, &mut back);
        assert_eq!(back[262], 262.0);
        assert_eq!(back[7], -1.0);
        assert!(StateSegments::all(4).is_all(4));
        assert!(!s.is_all(300));
    }
}
