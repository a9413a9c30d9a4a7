//! The worked example of docs/architecture.md in the exporter: the model written against
//! the model layer only gets a modelDescription.xml from the same generator as the four
//! FMU models, with its variables, units and value references.

#[path = "../../servo-model/tests/support/spring.rs"]
mod spring;

use build_fmu::describe::{generate_xml, XmlOptions};
use servo_model::fmus::{entry, ModelEntry};
use spring::Spring;

static SPRING: ModelEntry = entry::<Spring>();

#[test]
fn the_fifth_model_gets_its_model_description() {
    let desc = (SPRING.describe)();
    let xml = generate_xml(&desc, &XmlOptions::default()).expect("a valid description");
    assert!(xml.contains(r#"modelIdentifier="Spring""#), "{xml}");
    assert!(
        xml.contains(&format!(r#"guid="{}""#, SPRING.guid())),
        "{xml}"
    );
    for (vr, name) in ["F", "x", "v", "m", "k", "c", "x_start", "solver.step"]
        .iter()
        .enumerate()
    {
        let row = format!(r#"name="{name}" valueReference="{vr}""#);
        assert!(xml.contains(&row), "{row} in {xml}");
    }
    assert!(xml.contains(r#"unit="N.s/m""#), "{xml}");
}
