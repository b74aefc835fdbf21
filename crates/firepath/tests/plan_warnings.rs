//! Physically implausible but legal inputs (issue #15, class 7): `plan` prints one `warning:`
//! line for each — an altitude band above 10 km, wind faster than the airspeed, two UAVs with
//! identical start and goal — and goes on to plan.

mod common;

#[test]
fn implausible_inputs_warn_once_each_and_the_plan_goes_on() {
    let tmp = tempfile::tempdir().unwrap();
    let text = include_str!("../../uav/scenarios/default.toml")
        .replace("h_max_m = 200.0", "h_max_m = 11000.0")
        .replace("[[3.0, 1.0], [4.0, -0.5]]", "[[3.0, 1.0], [24.0, -7.0]]")
        .replace(
            "start = { x = 380.0, y = 855.0, agl_m = 150.0 }\ngoal = { x = 855.0, y = 427.5, agl_m = 150.0 }",
            "start = { x = 142.5, y = 760.0, agl_m = 150.0 }\ngoal = { x = 760.0, y = 190.0, agl_m = 150.0 }",
        );
    let scenario = tmp.path().join("odd.toml");
    std::fs::write(&scenario, text).unwrap();
    let out = tmp.path().join("out");
    let run = common::firepath_in(
        tmp.path(),
        &[
            "plan",
            common::p(&scenario),
            "--iterations",
            "2",
            "--figures",
            "none",
            "--out",
            common::p(&out),
        ],
    );
    assert_eq!(run.code, 0, "{}", run.stderr);
    let warnings: Vec<&str> = run
        .stderr
        .lines()
        .filter(|l| l.starts_with("warning: "))
        .collect();
    assert_eq!(warnings.len(), 4, "{}", run.stderr);
    let expect = [
        "odd.toml: field `altitude.h_max_m` = 11000",
        "odd.toml: field `wind.regions_mps[1][2]` = 25 m/s is faster than uav[1] (`uav1`)",
        "odd.toml: field `wind.regions_mps[1][2]` = 25 m/s is faster than uav[2] (`uav2`)",
        "odd.toml: uav[2] (`uav2`) has the same start and goal as uav[1] (`uav1`)",
    ];
    for (w, e) in warnings.iter().zip(expect) {
        assert!(w.contains(e), "{w}\nlacks {e}");
    }
    assert!(out.join("run.json").exists());
}
