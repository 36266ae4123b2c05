//! THE parameter table: one row per parameter, in the order of the
//! [`Params`](super::Params) fields. `Params::default`, `Params::set`/`get`, the
//! single-parameter checks of `Params::validate`, [`PARAM_NAMES`], the
//! unknown-key message, the GUI's parameter dialog and the parameter list
//! in docs/cli.md all come from here.

use super::spec::{Field, ParamGroup, ParamSpec, Range};

/// The accessor of a floating-point field.
macro_rules! real {
    ($field:ident) => {
        Field::Real {
            get: |p| p.$field,
            set: |p, v| p.$field = v,
        }
    };
}

/// The accessor of a `u64` field.
macro_rules! whole {
    ($field:ident) => {
        Field::Whole {
            get: |p| p.$field,
            set: |p, v| p.$field = v,
        }
    };
}

/// The accessor of a `u32` field.
macro_rules! count {
    ($field:ident) => {
        Field::Count {
            get: |p| p.$field,
            set: |p, v| p.$field = v,
        }
    };
}

/// The accessor of a `bool` field (a switch).
macro_rules! switch {
    ($field:ident) => {
        Field::Switch {
            get: |p| p.$field,
            set: |p, v| p.$field = v,
        }
    };
}

/// Every parameter of a run, in the order of the [`Params`](super::Params) fields (the
/// order of [`PARAM_NAMES`] and of the TOML/JSON format).
pub const PARAM_TABLE: &[ParamSpec] = &[
    ParamSpec {
        key: "walk_distance",
        label: "Walk distance",
        group: ParamGroup::Scenario,
        unit: "cells",
        doc: "straight-line distance start → goal when the goal is placed along the start heading (行走距离)",
        range: Range::Positive,
        default: 280.0,
        field: real!(walk_distance),
    },
    ParamSpec {
        key: "car_length",
        label: "Car length",
        group: ParamGroup::Car,
        unit: "cells",
        doc: "body length (车身长), centred on the reference point",
        range: Range::Positive,
        default: 30.0,
        field: real!(car_length),
    },
    ParamSpec {
        key: "car_width",
        label: "Car width",
        group: ParamGroup::Car,
        unit: "cells",
        doc: "body width (车身宽)",
        range: Range::Positive,
        default: 24.0,
        field: real!(car_width),
    },
    ParamSpec {
        key: "sensor_range",
        label: "Sensor range",
        group: ParamGroup::Sensor,
        unit: "cells",
        doc: "range of the sensor (传感器探测范围), also the straight free-walk check",
        range: Range::Positive,
        default: 150.0,
        field: real!(sensor_range),
    },
    ParamSpec {
        key: "fov_deg",
        label: "Field of view",
        group: ParamGroup::Sensor,
        unit: "°",
        doc: "angle the sensor sees, centred on the heading",
        range: Range::Degrees,
        default: 180.0,
        field: real!(fov_deg),
    },
    ParamSpec {
        key: "sensor_resolution_deg",
        label: "Sensor resolution",
        group: ParamGroup::Sensor,
        unit: "°",
        doc: "angle between two sensor rays (open in the patent)",
        range: Range::Positive,
        default: 1.0,
        field: real!(sensor_resolution_deg),
    },
    ParamSpec {
        key: "range_noise",
        label: "Range noise σ",
        group: ParamGroup::Sensor,
        unit: "cells",
        doc: "standard deviation of Gaussian range noise (0 = exact ranges)",
        range: Range::NonNegative,
        default: 0.0,
        field: real!(range_noise),
    },
    ParamSpec {
        key: "noise_seed",
        label: "Noise seed",
        group: ParamGroup::Sensor,
        unit: "",
        doc: "seed of the range-noise generator (same seed, same run)",
        range: Range::Whole,
        default: 0.0,
        field: whole!(noise_seed),
    },
    ParamSpec {
        key: "step",
        label: "Step",
        group: ParamGroup::Motion,
        unit: "cells",
        doc: "distance travelled per sensor reading, one cycle (步长)",
        range: Range::Positive,
        default: 0.02,
        field: real!(step),
    },
    ParamSpec {
        key: "small_arc_radius",
        label: "Small arc radius (Dscs)",
        group: ParamGroup::PolylineAntennae,
        unit: "cells",
        doc: "radius of the inner semicircle antenna Dscs",
        range: Range::Positive,
        default: 24.0,
        field: real!(small_arc_radius),
    },
    ParamSpec {
        key: "large_arc_radius",
        label: "Large arc radius (Dscb)",
        group: ParamGroup::PolylineAntennae,
        unit: "cells",
        doc: "radius of the outer semicircle antenna Dscb",
        range: Range::Positive,
        default: 26.0,
        field: real!(large_arc_radius),
    },
    ParamSpec {
        key: "rect_length",
        label: "Rectangle length",
        group: ParamGroup::PolylineAntennae,
        unit: "cells",
        doc: "length of the front rectangle antenna",
        range: Range::Positive,
        default: 80.0,
        field: real!(rect_length),
    },
    ParamSpec {
        key: "rect_width",
        label: "Rectangle width",
        group: ParamGroup::PolylineAntennae,
        unit: "cells",
        doc: "width of the front rectangle antenna (the patent: the large-arc diameter)",
        range: Range::Positive,
        default: 52.0,
        field: real!(rect_width),
    },
    ParamSpec {
        key: "rho",
        label: "Tentacle spread ρ",
        group: ParamGroup::Tentacles,
        unit: "",
        doc: "tentacle distribution: radii grow as R_min·ρ^k, so a larger ρ gathers tentacles near straight ahead",
        range: Range::AboveOne,
        default: 1.3,
        field: real!(rho),
    },
    ParamSpec {
        key: "min_turn_radius",
        label: "Minimum turning radius",
        group: ParamGroup::Motion,
        unit: "cells",
        doc: "tightest arc the car-like vehicle can drive (arc Bug)",
        range: Range::Positive,
        default: 60.0,
        field: real!(min_turn_radius),
    },
    ParamSpec {
        key: "tentacles_per_side",
        label: "Tentacles per side",
        group: ParamGroup::Tentacles,
        unit: "",
        doc: "tentacles on each side of straight ahead (open in the patent)",
        range: Range::OneTo64,
        default: 8.0,
        field: count!(tentacles_per_side),
    },
    ParamSpec {
        key: "tentacle_length",
        label: "Tentacle length",
        group: ParamGroup::Tentacles,
        unit: "cells",
        doc: "arc length of each tentacle (open in the patent)",
        range: Range::Positive,
        default: 120.0,
        field: real!(tentacle_length),
    },
    ParamSpec {
        key: "tentacle_spacing",
        label: "Tentacle spacing",
        group: ParamGroup::Tentacles,
        unit: "cells",
        doc: "spacing of a tentacle's sample points (open in the patent)",
        range: Range::Positive,
        default: 2.0,
        field: real!(tentacle_spacing),
    },
    ParamSpec {
        key: "small_rect_width",
        label: "Small rectangle width (Drecs)",
        group: ParamGroup::ArcAntennae,
        unit: "cells",
        doc: "width of the inner rectangular antenna Drecs",
        range: Range::Positive,
        default: 32.0,
        field: real!(small_rect_width),
    },
    ParamSpec {
        key: "large_rect_width",
        label: "Large rectangle width (Drecb)",
        group: ParamGroup::ArcAntennae,
        unit: "cells",
        doc: "width of the outer rectangular antenna Drecb",
        range: Range::Positive,
        default: 38.0,
        field: real!(large_rect_width),
    },
    ParamSpec {
        key: "rect_antenna_length",
        label: "Rectangle antenna length",
        group: ParamGroup::ArcAntennae,
        unit: "cells",
        doc: "length of both rectangular antennae, from the body centre or front (rect_antenna_from_front)",
        range: Range::Positive,
        default: 65.0,
        field: real!(rect_antenna_length),
    },
    ParamSpec {
        key: "rect_antenna_from_front",
        label: "Antenna length from the body front",
        group: ParamGroup::ArcAntennae,
        unit: "",
        doc: "1: rect_antenna_length is measured from the body front, as [0106] reads (L = xDs − xv, xv on the front); 0: from the body centre",
        range: Range::Switch,
        default: 0.0,
        field: switch!(rect_antenna_from_front),
    },
    ParamSpec {
        key: "straight_distance",
        label: "Straight distance",
        group: ParamGroup::BoundaryFollowing,
        unit: "cells",
        doc: "distance threshold of the straight phase of boundary following",
        range: Range::Positive,
        default: 20.0,
        field: real!(straight_distance),
    },
    ParamSpec {
        key: "approach_angle_deg",
        label: "Approach angle",
        group: ParamGroup::BoundaryFollowing,
        unit: "°",
        doc: "angle threshold of the approach turn of boundary following",
        range: Range::Degrees,
        default: 90.0,
        field: real!(approach_angle_deg),
    },
    ParamSpec {
        key: "leave_margin",
        label: "Leave margin",
        group: ParamGroup::BoundaryFollowing,
        unit: "cells",
        doc: "a leave point must be this much closer to the goal than the hit point",
        range: Range::NonNegative,
        default: 1.0,
        field: real!(leave_margin),
    },
    ParamSpec {
        key: "arc_reverse",
        label: "Arc Bug may reverse",
        group: ParamGroup::BoundaryFollowing,
        unit: "",
        doc: "1: arc Bug backs up in a multi-point turn when no forward way is on (bugsim's addition); 0: never, as [0124]–[0129] drive forward arcs only",
        range: Range::Switch,
        default: 1.0,
        field: switch!(arc_reverse),
    },
    ParamSpec {
        key: "arc_side_fixed",
        label: "Arc Bug obstacle side fixed H to L",
        group: ParamGroup::BoundaryFollowing,
        unit: "",
        doc: "1: arc Bug keeps the obstacle side judged at H until L ([0128]–[0129]); 0: judged again at every antenna touch",
        range: Range::Switch,
        default: 0.0,
        field: switch!(arc_side_fixed),
    },
    ParamSpec {
        key: "goal_tolerance",
        label: "Goal tolerance",
        group: ParamGroup::Scenario,
        unit: "cells",
        doc: "the run ends at the goal when the reference point is this close",
        range: Range::Positive,
        default: 0.5,
        field: real!(goal_tolerance),
    },
    ParamSpec {
        key: "max_steps",
        label: "Step limit",
        group: ParamGroup::RunLimits,
        unit: "cycles",
        doc: "the run ends with `step_limit` after this many cycles",
        range: Range::AtLeastOne,
        default: 2_000_000.0,
        field: whole!(max_steps),
    },
    ParamSpec {
        key: "stuck_steps",
        label: "Stuck after",
        group: ParamGroup::RunLimits,
        unit: "cycles",
        doc: "cycles with an unchanged pose after which the run ends `stuck`",
        range: Range::AtLeastOne,
        default: 50_000.0,
        field: whole!(stuck_steps),
    },
    ParamSpec {
        key: "trace_every",
        label: "Trace every",
        group: ParamGroup::RunLimits,
        unit: "cycles",
        doc: "keep every Nth pose in the trace (1 = all)",
        range: Range::AtLeastOne,
        default: 1.0,
        field: whole!(trace_every),
    },
];

/// The keys of [`PARAM_TABLE`], in its order: the names accepted by
/// [`Params::set`](super::Params::set).
pub const PARAM_NAMES: &[&str] = &{
    let mut names = [""; PARAM_TABLE.len()];
    let mut i = 0;
    while i < names.len() {
        names[i] = PARAM_TABLE[i].key;
        i += 1;
    }
    names
};

/// The row of parameter `key`, if there is one.
pub fn param_spec(key: &str) -> Option<&'static ParamSpec> {
    PARAM_TABLE.iter().find(|spec| spec.key == key)
}
