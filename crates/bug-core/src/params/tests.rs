//! Tests of the parameter table, validation and scenarios.
#![allow(clippy::field_reassign_with_default)]

use super::*;
use crate::geom::{Point, Pose, Vector};
use crate::map::OccupancyGrid;
use alloc::format;
use alloc::string::String;
use alloc::vec::Vec;

fn err(p: &Params) -> String {
    format!("{}", p.validate().expect_err("must be rejected"))
}

#[test]
fn defaults_are_the_patent_table_and_valid() {
    let p = Params::default();
    assert_eq!((p.walk_distance, p.car_length, p.car_width), (280.0, 30.0, 24.0));
    assert_eq!((p.sensor_range, p.fov_deg, p.step), (150.0, 180.0, 0.02));
    assert_eq!(
        (p.large_arc_radius, p.small_arc_radius, p.rect_length, p.rect_width),
        (26.0, 24.0, 80.0, 52.0)
    );
    assert_eq!((p.rho, p.min_turn_radius), (1.3, 60.0));
    assert_eq!(
        (p.large_rect_width, p.small_rect_width, p.rect_antenna_length),
        (38.0, 32.0, 65.0)
    );
    p.validate().expect("defaults are valid");
}

#[test]
fn each_rule_names_field_and_value() {
    let mut p = Params::default();
    p.car_length = f64::NAN;
    assert_eq!(err(&p), "car_length = NaN is not a finite number");
    let mut p = Params::default();
    p.car_width = -3.0;
    assert_eq!(err(&p), "car_width = -3 is out of range: must be greater than 0");
    let mut p = Params::default();
    p.fov_deg = 400.0;
    assert_eq!(err(&p), "fov_deg = 400 is out of range: must lie in (0, 360] degrees");
    let mut p = Params::default();
    p.fov_deg = 0.0;
    assert_eq!(err(&p), "fov_deg = 0 is out of range: must be greater than 0");
    let mut p = Params::default();
    p.small_arc_radius = 30.0;
    assert_eq!(
        err(&p),
        "antennae not nested: small_arc_radius = 30 must be less than large_arc_radius = 26"
    );
    let mut p = Params::default();
    p.large_arc_radius = 90.0;
    p.rect_width = 200.0;
    assert_eq!(
        err(&p),
        "antennae not nested: large_arc_radius = 90 must be less than rect_length = 80"
    );
    let mut p = Params::default();
    p.small_rect_width = 40.0;
    assert_eq!(
        err(&p),
        "antennae not nested: small_rect_width = 40 must be less than large_rect_width = 38"
    );
    let mut p = Params::default();
    p.rho = 1.0;
    assert_eq!(err(&p), "rho = 1 is out of range: must be greater than 1");
    let mut p = Params::default();
    p.step = 10.0;
    assert_eq!(
        err(&p),
        "step = 10 is out of range: must be less than small_arc_radius - car_length/2 and car_width/2"
    );
}

#[test]
fn set_parses_by_name_and_rejects_unknown() {
    let mut p = Params::default();
    p.set("step", "1.0").expect("known");
    assert_eq!(p.step, 1.0);
    p.set("max_steps", "1000").expect("known");
    assert_eq!(p.max_steps, 1000);
    assert!(matches!(p.set("warp", "1"), Err(ParamError::UnknownName(_))));
    let e = p.set("rho", "fast").expect_err("bad");
    assert_eq!(format!("{e}"), "parameter rho: 'fast' is not a valid number");
    for name in PARAM_NAMES {
        assert!(p.get(name).is_some(), "{name} readable");
    }
}

#[test]
fn scenario_rejects_start_goal_and_walk() {
    let mut map = OccupancyGrid::new(200, 100, 1.0, Vector::zeros()).expect("map");
    map.edit(|e| e.fill_rect(90, 0, 110, 99, true));
    let p = Params::default();
    let inside = Scenario::new(
        map.clone(),
        Pose::new(100.0, 50.0, 0.0),
        Point::new(20.0, 50.0),
        p.clone(),
        AlgorithmKind::GoToGoal,
    );
    assert_eq!(
        format!("{}", inside.validate().expect_err("start")),
        "start (100.00, 50.00) is inside an obstacle or outside the map"
    );
    let goal = Scenario::new(
        map.clone(),
        Pose::new(30.0, 50.0, 0.0),
        Point::new(100.0, 50.0),
        p.clone(),
        AlgorithmKind::GoToGoal,
    );
    assert_eq!(
        format!("{}", goal.validate().expect_err("goal")),
        "goal (100.00, 50.00) is inside an obstacle or outside the map"
    );
    let walk = Scenario::with_walk(map, Pose::new(30.0, 50.0, 0.0), p, AlgorithmKind::GoToGoal).expect_err("walk");
    assert_eq!(
        format!("{walk}"),
        "walk_distance = 280 leaves the map: the goal (310.00, 50.00) is outside it"
    );
}

#[test]
fn default_is_each_rows_default() {
    let p = Params::default();
    for spec in PARAM_TABLE {
        assert_eq!(spec.get(&p), spec.default_value(), "{}", spec.key);
        if spec.is_whole() {
            assert_eq!(spec.default_value().fract(), 0.0, "{} is whole", spec.key);
        }
        spec.check(spec.default_value()).expect("a default lies in its range");
    }
}

#[test]
fn names_are_the_table_keys_in_order() {
    let keys: Vec<&str> = PARAM_TABLE.iter().map(|s| s.key).collect();
    assert_eq!(PARAM_NAMES, keys.as_slice());
    for (i, key) in keys.iter().enumerate() {
        assert!(!keys[..i].contains(key), "{key} twice");
        assert_eq!(param_spec(key).map(|s| s.key), Some(*key));
    }
    assert!(param_spec("warp").is_none());
}

/// Each row reads and writes the field its key names: the key is the serde
/// field (the TOML/JSON format), in declaration order, and setting a row
/// changes that field and no other.
#[cfg(feature = "serde")]
#[test]
fn each_row_reaches_the_field_its_key_names() {
    let json = |p: &Params| serde_json::to_value(p).expect("json");
    let base = json(&Params::default());
    let text = serde_json::to_string(&Params::default()).expect("json");
    let positions: Vec<usize> = PARAM_NAMES
        .iter()
        .map(|k| text.find(&format!("\"{k}\":")).expect("a serde field per key"))
        .collect();
    assert!(positions.windows(2).all(|w| w[0] < w[1]), "declaration order");
    assert_eq!(
        base.as_object().expect("object").len(),
        PARAM_TABLE.len(),
        "a row per field"
    );
    for spec in PARAM_TABLE {
        let mut p = Params::default();
        if spec.is_switch() {
            let flipped = 1.0 - spec.default_value();
            spec.set_text(&mut p, if flipped == 1.0 { " on " } else { " off " })
                .expect("a switch parses on and off");
            assert_eq!(spec.get(&p), flipped, "{}", spec.key);
            let mut changed = json(&p);
            assert_eq!(changed[spec.key].as_bool(), Some(flipped == 1.0), "{}", spec.key);
            changed[spec.key] = base[spec.key].clone();
            assert_eq!(changed, base, "{} changes only its field", spec.key);
            continue;
        }
        spec.set_text(&mut p, " 7 ").expect("7 parses for every kind");
        assert_eq!(spec.get(&p), 7.0, "{}", spec.key);
        let mut changed = json(&p);
        assert_eq!(changed[spec.key].as_f64(), Some(7.0), "{}", spec.key);
        changed[spec.key] = base[spec.key].clone();
        assert_eq!(changed, base, "{} changes only its field", spec.key);
    }
}

#[test]
fn unknown_key_names_the_nearest_key_in_one_short_line() {
    let message = |key| Params::default().set(key, "1").expect_err("unknown").to_string();
    assert_eq!(
        message("sensor_rnge"),
        "unknown parameter 'sensor_rnge' (did you mean 'sensor_range'?)"
    );
    assert_eq!(message("STEP"), "unknown parameter 'STEP' (did you mean 'step'?)");
    assert_eq!(
        message("warp"),
        "unknown parameter 'warp' (the keys are listed in docs/cli.md)"
    );
    assert!(message("walk_distanc").len() < 80);
}

#[test]
fn huge_finite_values_are_refused_and_printed_short() {
    for key in [
        "sensor_range",
        "tentacle_length",
        "walk_distance",
        "car_length",
        "range_noise",
    ] {
        let mut p = Params::default();
        p.set(key, "1e308").expect("parses");
        assert_eq!(err(&p), format!("{key} = 1e308 is out of range: must be at most 1e6"));
    }
    let mut p = Params::default();
    p.set("rho", "1e300").expect("parses");
    assert_eq!(err(&p), "rho = 1e300 is out of range: must be at most 100");
}

#[test]
fn tentacle_sampling_is_bounded() {
    // 1e-308 spacing is within its own range but asks for 10^310 samples.
    let mut p = Params::default();
    p.set("tentacle_spacing", "1e-308").expect("parses");
    assert_eq!(
        err(&p),
        "tentacle_spacing = 1e-308 is out of range: must not exceed tentacle_length and give at most 10000 samples"
    );
    // A fine sampling within the bound still validates: 120 / 0.0125 = 9600.
    p.tentacle_spacing = 0.0125;
    assert!(p.validate().is_ok());
}

#[test]
fn whole_numbers_parse_as_such() {
    let mut p = Params::default();
    let e = p.set("max_steps", "1.5").expect_err("not whole");
    assert_eq!(e.to_string(), "parameter max_steps: '1.5' is not a valid whole number");
    let e = p.set("tentacles_per_side", "5000000000").expect_err("too large");
    assert_eq!(
        e.to_string(),
        "tentacles_per_side = 5e9 is out of range: must lie in 1..=64"
    );
    p.set("tentacles_per_side", "65").expect("parses");
    assert_eq!(err(&p), "tentacles_per_side = 65 is out of range: must lie in 1..=64");
    let mut p = Params::default();
    p.trace_every = 0;
    assert_eq!(err(&p), "trace_every = 0 is out of range: must be at least 1");
    let mut p = Params::default();
    p.leave_margin = -1.0;
    assert_eq!(err(&p), "leave_margin = -1 is out of range: must not be negative");
}

#[test]
fn ranges_read_as_symbols() {
    let text = |key| param_spec(key).expect("known").range_text();
    assert_eq!(text("car_length"), "(0, 1e6]");
    assert_eq!(text("fov_deg"), "(0, 360]");
    assert_eq!(text("rho"), "(1, 100]");
    assert_eq!(text("tentacles_per_side"), "1..=64");
    assert_eq!(text("range_noise"), "[0, 1e6]");
    assert_eq!(text("noise_seed"), ">= 0");
    // A bounded range below 0 still says "greater than 0", as a size does.
    let mut p = Params::default();
    p.rho = 0.0;
    assert_eq!(err(&p), "rho = 0 is out of range: must be greater than 0");
}

#[test]
fn every_group_is_shown_and_labelled() {
    for &group in ParamGroup::ALL {
        assert!(PARAM_TABLE.iter().any(|s| s.group == group), "{group:?} has a row");
        assert!(!group.label().is_empty());
    }
    for spec in PARAM_TABLE {
        assert!(ParamGroup::ALL.contains(&spec.group), "{}", spec.key);
        assert!(!spec.label.is_empty() && !spec.doc.is_empty(), "{}", spec.key);
        assert!(!spec.doc.contains('\n'), "{}: one line", spec.key);
    }
}

#[test]
fn algorithm_names_parse_and_the_error_lists_them() {
    for &kind in AlgorithmKind::ALL {
        assert_eq!(kind.name().parse::<AlgorithmKind>(), Ok(kind));
    }
    let e = "warp-bug".parse::<AlgorithmKind>().expect_err("unknown");
    assert_eq!(
        e.to_string(),
        "unknown algorithm 'warp-bug' (known: go-to-goal, polyline-bug, arc-bug, bug0, bug1, bug2, dist-bug, alg1, alg2, tangent-bug)"
    );
}

#[test]
fn a_switch_takes_0_1_on_off_true_false_and_nothing_else() {
    let mut p = Params::default();
    for (text, on) in [
        ("0", false),
        ("on", true),
        ("false", false),
        ("1", true),
        ("off", false),
        ("true", true),
    ] {
        p.set("arc_reverse", text).expect("a switch word");
        assert_eq!(p.arc_reverse, on, "{text}");
    }
    let e = p.set("arc_reverse", "2").expect_err("not a switch");
    assert_eq!(
        e.to_string(),
        "parameter arc_reverse: '2' is not a valid switch (0 or 1)"
    );
    assert_eq!(
        Range::Switch.check("arc_reverse", 0.5).map_err(|e| e.to_string()),
        Err("arc_reverse = 0.5 is out of range: must be 0 (off) or 1 (on)".into())
    );
}

#[test]
fn the_antenna_reach_counts_from_the_front_only_when_asked() {
    let mut p = Params::default();
    assert_eq!(p.rect_antenna_reach(), 65.0);
    p.rect_antenna_from_front = true;
    assert_eq!(p.rect_antenna_reach(), 15.0 + 65.0);
    p.rect_antenna_length = 140.0;
    let e = p.validate().expect_err("155 beyond the sensor's 150");
    assert!(
        e.to_string().contains("car_length / 2 + rect_antenna_length = 155"),
        "{e}"
    );
}

/// Files written before the switches existed load with today's behaviour:
/// a missing switch takes its default.
#[cfg(feature = "serde")]
#[test]
fn a_file_without_the_switches_loads_with_their_defaults() {
    let p: Params = serde_json::from_str(r#"{"step": 1.0, "car_length": 30.0}"#).expect("an old file");
    assert_eq!(
        p,
        Params {
            step: 1.0,
            ..Params::default()
        }
    );
    assert!(p.arc_reverse && !p.rect_antenna_from_front && !p.arc_side_fixed);
    let literal: Params =
        serde_json::from_str(r#"{"arc_reverse": false, "rect_antenna_from_front": true}"#).expect("switches");
    assert!(!literal.arc_reverse && literal.rect_antenna_from_front && !literal.arc_side_fixed);
}
