//! The FMI 3.0 model descriptions: the committed `modelDescription/fmi3/*.xml` are what the
//! writer produces; each is the 2.0 description of the same model in 3.0 form (same
//! variables, value references and dependencies, checked against the parsed 2.0 XML; the
//! rows of an array's elements as one array variable, the structural parameters as UInt64),
//! plus `time` and the event indicators at the value references of `TrailingVrs`; the
//! arrays of the controller models; the toy's header, flags and rejections.

mod arrays;
mod structure;
mod variables;

#[path = "../common/mod.rs"]
mod common;

use build_fmu::describe::{self, XmlOptions};
use build_fmu::describe3::{
    self, event_indicator_name, generate_xml, parse_xml, validate, DEPENDENCY_KIND,
    STRUCTURAL_PARAMETER, TIME_DESCRIPTION,
};
use build_fmu::schema::ScalarVariable;
use build_fmu::schema3::{Dimension, FmiModelDescription, Unknown, Variable};
use build_fmu::{
    committed_xml3_dir, describe_entry, golden_xml, golden_xml3, packaged_xml3, Error,
};
use common::{idx, toy, toy3};
use servo_model::arrays::Extent;
use servo_model::dyn_model::TrailingVrs;
use servo_model::fmus::{FmuDescriptor, MODELS};
use servo_model::variables::Causality;
use std::collections::{BTreeSet, HashMap};

const REGENERATE: &str = "cargo run -p build-fmu -- --write-xml modelDescription";

/// Both descriptions of every registered model: (descriptor, 2.0, 3.0), parsed back.
fn models() -> Vec<(
    FmuDescriptor,
    build_fmu::schema::FmiModelDescription,
    FmiModelDescription,
)> {
    MODELS
        .iter()
        .map(|e| {
            let desc = describe_entry(e).unwrap_or_else(|err| panic!("{err}"));
            let md2 = describe::parse_xml(&golden_xml(&desc).unwrap()).unwrap();
            let md3 = parse_xml(&golden_xml3(&desc).unwrap())
                .unwrap_or_else(|err| panic!("{}: {err}", e.model_identifier));
            (desc, md2, md3)
        })
        .collect()
}

fn by_vr(md3: &FmiModelDescription) -> HashMap<u32, &Variable> {
    let mut m = HashMap::new();
    for v in &md3.model_variables.variables {
        assert!(
            m.insert(v.value_reference(), v).is_none(),
            "valueReference {} twice",
            v.value_reference()
        );
    }
    m
}

fn refs(list: Option<&str>) -> Option<BTreeSet<u32>> {
    list.map(|s| s.split_whitespace().map(|x| x.parse().unwrap()).collect())
}
