//! Array variables over the scalar variable table: how an interface with arrays (FMI 3.0)
//! groups consecutive scalar rows into one array variable, and which Integer parameters
//! are structural (they size arrays). Model layer: no FMI types; the FMI 3.0 face and the
//! exporter both read it, FMI 2.0 ignores it (there every element stays a scalar).
//!
//! An array variable takes the value reference of its element 0; its elements are the
//! consecutive rows `vr, vr + 1, ..., vr + capacity - 1` of the table or of the Model
//! Exchange rows (which follow the table), so the one scalar core serves both views and an
//! FMU state taken under one view is a state of the other. Elements beyond the current size
//! (nodes beyond the node count) are not part of the array: they keep their values and, as
//! Model Exchange states, are not listed.
//!
//! The weights of the three networks are the arrays `weights.W1..3` of shape
//! `[net.grid1][net.grid2][net.grid3]` (node j = (a grid2 + b) grid3 + c, the order of
//! [`crate::controller::NetworkConfig`], row-major as FMI 3.0 serializes arrays), so their
//! size is the grid product whatever the basis: with the constant basis (`net.gaussian =
//! false`, one node per network) the default grid 1 x 1 x 1 gives exactly the paper's
//! three weights; a larger grid with the constant basis keeps the extra elements inactive
//! (derivative 0), as FMI 2.0 does for its 256 slots.

/// How many elements an array has.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Extent {
    /// A fixed count (FMI 3.0 `<Dimension start="n"/>`).
    Fixed(u32),
    /// The product of the current values of the structural parameters at these value
    /// references (one `<Dimension valueReference=".."/>` each), in that order.
    Structural([u32; 3]),
}

/// One array variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArrayVar {
    /// Value reference of the array = of its element 0.
    pub vr: u32,
    pub name: &'static str,
    pub description: &'static str,
    pub extent: Extent,
    /// The largest number of elements: the rows `vr .. vr + capacity` are its elements.
    pub capacity: u32,
}

impl ArrayVar {
    /// Whether `vr` is one of the element rows after element 0 (a row that is not a
    /// variable of the array view): its element index.
    pub fn inner_element(&self, vr: u32) -> Option<u32> {
        let k = vr.checked_sub(self.vr)?;
        (k > 0 && k < self.capacity).then_some(k)
    }
}

/// Declaration of an array by row names, resolved to value references once per model
/// ([`ArrayLayout::resolve`]).
#[derive(Debug, Clone, Copy)]
pub struct ArraySpec {
    /// Name of the row of element 0.
    pub first: &'static str,
    pub name: &'static str,
    pub description: &'static str,
    pub size: SpecSize,
}

/// The size of an [`ArraySpec`].
#[derive(Debug, Clone, Copy)]
pub enum SpecSize {
    Fixed(u32),
    /// The product of these structural Integer parameters (by name), at most `capacity`.
    Structural {
        dims: [&'static str; 3],
        capacity: u32,
    },
}

/// The arrays and structural parameters of one model (empty: scalars only).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ArrayLayout {
    /// Value references of the structural parameters (Integer table rows, each >= 1).
    pub structural: Vec<u32>,
    /// The arrays, by increasing value reference; their element rows do not overlap.
    pub arrays: Vec<ArrayVar>,
}

impl ArrayLayout {
    /// Whether `vr` lies within the rows the arrays cover (a quick test before the
    /// searches of [`ArrayLayout::array`] and [`ArrayLayout::inner_element`]).
    #[inline]
    pub fn covers(&self, vr: u32) -> bool {
        match (self.arrays.first(), self.arrays.last()) {
            (Some(a), Some(b)) => vr >= a.vr && vr < b.vr + b.capacity,
            _ => false,
        }
    }
}

impl ArrayLayout {
    /// The array whose value reference is `vr`.
    pub fn array(&self, vr: u32) -> Option<&ArrayVar> {
        self.arrays
            .binary_search_by_key(&vr, |a| a.vr)
            .ok()
            .map(|i| &self.arrays[i])
    }

    /// The array `vr` is an inner element row of (not element 0), and the element index.
    pub fn inner_element(&self, vr: u32) -> Option<(&ArrayVar, u32)> {
        let i = self.arrays.partition_point(|a| a.vr <= vr).checked_sub(1)?;
        let a = &self.arrays[i];
        a.inner_element(vr).map(|k| (a, k))
    }

    pub fn is_structural(&self, vr: u32) -> bool {
        self.structural.contains(&vr)
    }
}

/// The smallest and largest value of a structural parameter.
pub const STRUCTURAL_RANGE: (i32, i32) = (1, i32::MAX);

/// Index ranges of the full state vector (at most [`StateSegments::MAX`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateSegments {
    ranges: [(u32, u32); StateSegments::MAX],
    count: usize,
}

impl Default for StateSegments {
    fn default() -> Self {
        StateSegments {
            ranges: [(0, 0); StateSegments::MAX],
            count: 0,
        }
    }
}

impl StateSegments {
    pub const MAX: usize = 16;

    /// One range over all `n` states.
    pub fn all(n: usize) -> StateSegments {
        let mut s = StateSegments::default();
        s.push(0, n);
        s
    }

    /// Appends a range (empty ones are dropped, a contiguous one is merged).
    pub(crate) fn push(&mut self, start: usize, count: usize) {
        if count == 0 {
            return;
        }
        if self.count > 0 {
            let (s, c) = &mut self.ranges[self.count - 1];
            if (*s + *c) as usize == start {
                *c += count as u32;
                return;
            }
        }
        if self.count < Self::MAX {
            self.ranges[self.count] = (start as u32, count as u32);
            self.count += 1;
        }
    }

    pub fn ranges(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.ranges[..self.count]
            .iter()
            .map(|&(s, c)| (s as usize, c as usize))
    }

    /// Number of listed states.
    pub fn len(&self) -> usize {
        self.ranges().map(|(_, c)| c).sum()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Whether the listed states are the full vector of `n`.
    pub fn is_all(&self, n: usize) -> bool {
        n == 0 || (self.count == 1 && self.ranges[0] == (0, n as u32))
    }

    /// Full-vector index of listed state `i`.
    pub fn full_index(&self, mut i: usize) -> Option<usize> {
        for (s, c) in self.ranges() {
            if i < c {
                return Some(s + i);
            }
            i -= c;
        }
        None
    }

    /// Copies the listed states of `full` into `listed` (`listed.len() == self.len()`).
    pub fn gather(&self, full: &[f64], listed: &mut [f64]) {
        let mut o = 0;
        for (s, c) in self.ranges() {
            listed[o..o + c].copy_from_slice(&full[s..s + c]);
            o += c;
        }
    }

    /// Writes `listed` into the listed positions of `full`.
    pub fn scatter(&self, listed: &[f64], full: &mut [f64]) {
        let mut o = 0;
        for (s, c) in self.ranges() {
            full[s..s + c].copy_from_slice(&listed[o..o + c]);
            o += c;
        }
    }
}
