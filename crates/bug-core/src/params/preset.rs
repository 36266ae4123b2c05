//! [`Preset`]: a named set of parameter values applied on top of the
//! defaults (`bugsim run --preset patent-literal`, the GUI's
//! Parameters → Preset).
//!
//! The default preset is bugsim's reading of the patent, the parameter
//! table's defaults. The literal preset reads arc Bug as the patent's text
//! does where bugsim's default departs from it; each of its values names
//! the paragraph it follows ([`Preset::values`]).

use core::fmt;
use core::str::FromStr;

use super::{Params, param_spec};

/// A named set of parameter values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Preset {
    /// The parameter table's defaults (bugsim's reading).
    Default,
    /// Arc Bug as the patent's text reads, on top of the defaults.
    PatentLiteral,
}

/// One value of a preset: the parameter's key, its value, and why.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PresetValue {
    /// The parameter's key.
    pub key: &'static str,
    /// Its value in the preset.
    pub value: f64,
    /// The patent paragraph it follows, in one line.
    pub why: &'static str,
}

/// The literal preset's values, on top of the defaults.
const PATENT_LITERAL: &[PresetValue] = &[
    PresetValue {
        key: "arc_reverse",
        value: 0.0,
        why: "[0124]–[0129]: arc Bug turns smoothly on forward arcs (tentacles from the centre forward); backing up is not in the patent",
    },
    PresetValue {
        key: "rect_antenna_from_front",
        value: 1.0,
        why: "[0106]: the rectangle antenna length is |xDs − xv|, from the body's front edge xv, so Drecs reaches 65 past the front",
    },
    PresetValue {
        key: "arc_side_fixed",
        value: 1.0,
        why: "[0128]–[0129]: the side is judged on entering boundary following and later turns repeat it (and [0122] fixes it from H to L)",
    },
];

/// A preset name that is none of [`Preset::ALL`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown preset '{0}' (the presets are default, patent-literal)")]
pub struct UnknownPreset(pub alloc::string::String);

impl Preset {
    /// Every preset, in menu order.
    pub const ALL: &'static [Preset] = &[Preset::Default, Preset::PatentLiteral];

    /// Its name on the command line (`default`, `patent-literal`).
    pub fn name(self) -> &'static str {
        match self {
            Preset::Default => "default",
            Preset::PatentLiteral => "patent-literal",
        }
    }

    /// Its name in the GUI ("default", "patent (literal)").
    pub fn label(self) -> &'static str {
        match self {
            Preset::Default => "default",
            Preset::PatentLiteral => "patent (literal)",
        }
    }

    /// The values it sets on top of the defaults (none for
    /// [`Preset::Default`]).
    pub fn values(self) -> &'static [PresetValue] {
        match self {
            Preset::Default => &[],
            Preset::PatentLiteral => PATENT_LITERAL,
        }
    }

    /// Writes its values into `p`, leaving every other parameter as it is.
    /// [`Preset::Default`] writes the defaults of the parameters the other
    /// presets set, so applying it undoes them.
    pub fn apply(self, p: &mut Params) {
        for key in Self::keys() {
            if let Some(spec) = param_spec(key) {
                let value = self
                    .values()
                    .iter()
                    .find(|v| v.key == key)
                    .map_or(spec.default_value(), |v| v.value);
                spec.write(p, value);
            }
        }
    }

    /// The defaults with its values.
    pub fn params(self) -> Params {
        let mut p = Params::default();
        self.apply(&mut p);
        p
    }

    /// The preset `p` is in: the one whose values the parameters any
    /// preset sets all have in `p` (`None` when they are mixed).
    pub fn of(p: &Params) -> Option<Preset> {
        Self::ALL.iter().copied().find(|&preset| {
            let mut with = p.clone();
            preset.apply(&mut with);
            with == *p
        })
    }

    /// The keys some preset sets.
    fn keys() -> impl Iterator<Item = &'static str> {
        PATENT_LITERAL.iter().map(|v| v.key)
    }
}

impl fmt::Display for Preset {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Preset {
    type Err = UnknownPreset;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .iter()
            .copied()
            .find(|p| p.name() == s.trim())
            .ok_or_else(|| UnknownPreset(s.into()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::string::ToString;

    #[test]
    fn the_literal_preset_sets_its_three_switches_and_nothing_else() {
        let literal = Preset::PatentLiteral.params();
        let d = Params::default();
        assert!(!literal.arc_reverse && d.arc_reverse);
        assert!(literal.rect_antenna_from_front && !d.rect_antenna_from_front);
        assert!(literal.arc_side_fixed && !d.arc_side_fixed);
        let mut back = literal.clone();
        back.arc_reverse = d.arc_reverse;
        back.rect_antenna_from_front = d.rect_antenna_from_front;
        back.arc_side_fixed = d.arc_side_fixed;
        assert_eq!(back, d);
        literal.validate().expect("the literal preset is valid");
    }

    #[test]
    fn applying_a_preset_keeps_other_parameters_and_default_undoes_literal() {
        let mut p = Params {
            step: 1.0,
            ..Params::default()
        };
        Preset::PatentLiteral.apply(&mut p);
        assert_eq!((p.step, p.arc_reverse), (1.0, false));
        assert_eq!(Preset::of(&p), Some(Preset::PatentLiteral));
        Preset::Default.apply(&mut p);
        assert_eq!(
            p,
            Params {
                step: 1.0,
                ..Params::default()
            }
        );
        assert_eq!(Preset::of(&p), Some(Preset::Default));
        p.arc_reverse = false;
        assert_eq!(Preset::of(&p), None, "mixed");
    }

    #[test]
    fn names_parse_back_and_a_bad_name_says_which_there_are() {
        for &p in Preset::ALL {
            assert_eq!(p.name().parse::<Preset>(), Ok(p));
        }
        let e = "literal".parse::<Preset>().expect_err("unknown");
        assert_eq!(
            e.to_string(),
            "unknown preset 'literal' (the presets are default, patent-literal)"
        );
    }

    #[test]
    fn every_preset_value_is_a_key_in_its_range() {
        for &p in Preset::ALL {
            for v in p.values() {
                let spec = param_spec(v.key).expect("a key of the table");
                spec.check(v.value).expect("in range");
                assert_ne!(v.value, spec.default_value(), "{} differs from the default", v.key);
            }
        }
    }
}
