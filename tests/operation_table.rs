//! The one operation table (`src/operations.rs`) against the exports of both faces: every
//! exported function that takes an instance has its row, and one C name names one operation.

use servo_fmu::operations::{Function, Row};

use std::collections::BTreeSet;

/// Per version: the names of the operations that exist in it, which must be exactly
/// the exported functions that take an instance.
fn names(row: fn(Function) -> Row) -> BTreeSet<&'static str> {
    Function::ALL
        .iter()
        .map(|&f| row(f))
        .filter(|r| !r.cs.is_empty() || !r.me.is_empty())
        .map(|r| r.name)
        .collect()
}

fn exported(list: &[&'static str], without: &[&str]) -> BTreeSet<&'static str> {
    list.iter()
        .copied()
        .filter(|n| !without.contains(n))
        .collect()
}

#[test]
fn the_table_names_every_export_that_takes_an_instance() {
    let fmi2 = exported(
        &servo_fmu::fmi2::EXPORTED_FUNCTIONS,
        &["fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2Instantiate"],
    );
    assert_eq!(names(Function::fmi2), fmi2);
    // fmi3ActivateModelPartition (Scheduled Execution, not offered) is exported and
    // legal in no state of the two interfaces served
    let mut fmi3 = names(Function::fmi3);
    fmi3.insert("fmi3ActivateModelPartition");
    let want = exported(
        &servo_fmu::fmi3::EXPORTED_FUNCTIONS,
        &[
            "fmi3GetVersion",
            "fmi3InstantiateModelExchange",
            "fmi3InstantiateCoSimulation",
            "fmi3InstantiateScheduledExecution",
        ],
    );
    assert_eq!(fmi3, want);
}

#[test]
fn one_row_per_operation_and_one_operation_per_name() {
    let all: BTreeSet<String> = Function::ALL.iter().map(|f| format!("{f:?}")).collect();
    assert_eq!(all.len(), Function::ALL.len());
    // a C name names one operation, but fmi3EnterInitializationMode, which carries
    // FMI 2.0's fmi2SetupExperiment
    for row in [Function::fmi2 as fn(Function) -> Row, Function::fmi3] {
        let mut seen = BTreeSet::new();
        for &f in Function::ALL {
            let r = row(f);
            if r.cs.is_empty() && r.me.is_empty() {
                continue;
            }
            let fresh = seen.insert(r.name);
            assert!(
                fresh || (r.name == "fmi3EnterInitializationMode"),
                "{} twice",
                r.name
            );
        }
    }
}
