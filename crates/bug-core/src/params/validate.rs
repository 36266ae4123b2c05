//! [`Params::validate`]: each parameter against its own [`Range`](super::Range)
//! (from the table), then the [`CROSS_RULES`] between parameters, written
//! here once and listed in docs/cli.md.

use super::{PARAM_TABLE, ParamError, Params};

/// A rule between parameters: what it says, and its check.
#[derive(Debug, Clone, Copy)]
pub struct CrossRule {
    /// The rule in one line, as the docs list it: the formula in backticks,
    /// then why.
    pub doc: &'static str,
    /// The check; the error names the parameters and their values.
    pub check: fn(&Params) -> Result<(), ParamError>,
}

/// The rules between parameters, in the order [`Params::validate`] checks
/// them: the patent's nesting of the antennae (the small arc reaches past
/// the body's front, small arc < large arc < rectangle length, the
/// rectangle contains both arcs, every antenna lies inside the sensor
/// range), the sensor's ray count, the tentacle sampling, and a step short
/// enough that a contact is seen before the body reaches the obstacle.
pub const CROSS_RULES: &[CrossRule] = &[
    CrossRule {
        doc: "`sensor_resolution_deg <= fov_deg` and `fov_deg / sensor_resolution_deg <= 7200`: the angle between rays fits the field of view, at most 7200 rays",
        check: |p| {
            rule(
                "sensor_resolution_deg",
                p.sensor_resolution_deg,
                p.sensor_resolution_deg <= p.fov_deg && p.fov_deg / p.sensor_resolution_deg <= 7200.0,
                "must not exceed fov_deg and give at most 7200 rays",
            )
        },
    },
    CrossRule {
        doc: "`tentacle_spacing <= tentacle_length` and `tentacle_length / tentacle_spacing <= 10000`: at least one sample point along each tentacle, at most 10 000",
        check: |p| {
            rule(
                "tentacle_spacing",
                p.tentacle_spacing,
                p.tentacle_spacing <= p.tentacle_length && p.tentacle_length / p.tentacle_spacing <= 10_000.0,
                "must not exceed tentacle_length and give at most 10000 samples",
            )
        },
    },
    CrossRule {
        doc: "`car_length / 2 < small_arc_radius < large_arc_radius < rect_length`: the antennae nest outward from the body front",
        check: |p| {
            nested(
                "car_length / 2",
                p.car_length / 2.0,
                "small_arc_radius",
                p.small_arc_radius,
            )?;
            nested(
                "small_arc_radius",
                p.small_arc_radius,
                "large_arc_radius",
                p.large_arc_radius,
            )?;
            nested("large_arc_radius", p.large_arc_radius, "rect_length", p.rect_length)
        },
    },
    CrossRule {
        doc: "`rect_width >= 2 · large_arc_radius`: the rectangle contains both arcs",
        check: |p| {
            rule(
                "rect_width",
                p.rect_width,
                p.rect_width >= 2.0 * p.large_arc_radius,
                "must be at least the large-arc diameter (the rectangle contains both arcs)",
            )
        },
    },
    CrossRule {
        doc: "`rect_length < sensor_range`: the sensor sees the whole antenna",
        check: |p| within_sensor("rect_length", p.rect_length, p),
    },
    CrossRule {
        doc: "`car_width < small_rect_width < large_rect_width`: arc Bug's rectangles nest outward from the body",
        check: |p| {
            nested("car_width", p.car_width, "small_rect_width", p.small_rect_width)?;
            nested(
                "small_rect_width",
                p.small_rect_width,
                "large_rect_width",
                p.large_rect_width,
            )
        },
    },
    CrossRule {
        doc: "`car_length / 2 < reach < sensor_range`, reach = `rect_antenna_length` (+ `car_length / 2` with `rect_antenna_from_front`): they reach past the body front and stay in sight",
        check: |p| {
            let name = match p.rect_antenna_from_front {
                true => "car_length / 2 + rect_antenna_length",
                false => "rect_antenna_length",
            };
            let reach = p.rect_antenna_reach();
            nested("car_length / 2", p.car_length / 2.0, name, reach)?;
            within_sensor(name, reach, p)
        },
    },
    CrossRule {
        doc: "`step < small_arc_radius - car_length / 2` and `step < car_width / 2`: \
              a contact is seen before one step carries the body onto it",
        check: |p| {
            rule(
                "step",
                p.step,
                p.step < p.small_arc_radius - p.car_length / 2.0 && p.step < p.car_width / 2.0,
                "must be less than small_arc_radius - car_length/2 and car_width/2",
            )
        },
    },
];

impl Params {
    /// Checks every rule a run relies on: each parameter against its
    /// table row's range, in table order, then the [`CROSS_RULES`]. The
    /// first broken one is returned.
    pub fn validate(&self) -> Result<(), ParamError> {
        for spec in PARAM_TABLE {
            spec.check(spec.get(self))?;
        }
        for cross in CROSS_RULES {
            (cross.check)(self)?;
        }
        Ok(())
    }
}

fn nested(inner: &'static str, a: f64, outer: &'static str, b: f64) -> Result<(), ParamError> {
    if a < b {
        Ok(())
    } else {
        Err(ParamError::NotNested {
            inner,
            inner_value: a,
            outer,
            outer_value: b,
        })
    }
}

/// An antenna reaching less far than the sensor sees. The `EPSILON` is
/// the first version's, kept bit for bit: it is lost in rounding for a
/// range of 2 or more and lets a shorter range equal the antenna.
fn within_sensor(inner: &'static str, value: f64, p: &Params) -> Result<(), ParamError> {
    nested(inner, value, "sensor_range", p.sensor_range + f64::EPSILON)
}

fn rule(field: &'static str, value: f64, ok: bool, rule: &'static str) -> Result<(), ParamError> {
    if ok {
        Ok(())
    } else {
        Err(ParamError::OutOfRange { field, value, rule })
    }
}
