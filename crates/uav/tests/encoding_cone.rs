//! Issue 14, item 3: `[encoding] azimuth_half_width_deg` (default 45 = the paper's `φ0 ± π/4`,
//! at most 90) sets the azimuth bounds; values outside `(0, 90]` are typed errors.

use moo::Problem;
use uav::scenario::report::problem_for;
use uav::scenario::Scenario;

fn with_cone(line: &str) -> Result<Scenario, String> {
    let (_, text) = uav::scenario::bundled::get("default").unwrap();
    let text = format!("{text}\n[encoding]\n{line}\n");
    Scenario::from_toml_str(&text, ".").map_err(|e| e.to_string())
}

fn phi_half_width(s: &Scenario) -> f64 {
    let p = problem_for(s, &s.uavs[0]).unwrap();
    let b = p.bounds();
    (b.upper()[2] - b.lower()[2]) / 2.0
}

#[test]
fn the_default_cone_is_the_papers_and_wider_cones_widen_the_azimuth_bounds() {
    let s = Scenario::bundled("default").unwrap();
    assert_eq!(s.azimuth_half_width_deg, 45.0);
    assert!((phi_half_width(&s) - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
    let wide = with_cone("azimuth_half_width_deg = 90").unwrap();
    assert!((phi_half_width(&wide) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    let p = problem_for(&wide, &wide.uavs[0]).unwrap();
    let phi0 = p.encoding().phi0_rad();
    assert!((p.bounds().lower()[2] - (phi0 - std::f64::consts::FRAC_PI_2)).abs() < 1e-12);
    // ρ and ψ bounds do not change.
    let narrow = problem_for(&s, &s.uavs[0]).unwrap();
    assert_eq!(p.bounds().upper()[0], narrow.bounds().upper()[0]);
    assert_eq!(p.bounds().upper()[1], narrow.bounds().upper()[1]);
}

#[test]
fn cones_outside_0_to_90_degrees_are_typed_errors() {
    for bad in ["0", "-10", "90.5", "180"] {
        let err = with_cone(&format!("azimuth_half_width_deg = {bad}")).unwrap_err();
        assert!(
            err.contains("encoding.azimuth_half_width_deg") && err.contains("(0, 90]"),
            "{bad}: {err}"
        );
    }
    let err = with_cone("azimuth_width = 30").unwrap_err();
    assert!(err.contains("azimuth_width"), "{err}");
}
