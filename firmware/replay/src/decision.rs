//! One decision as one line of text whose every number is an f64's bit
//! pattern in hex, so two runs agree exactly when their lines are equal.

use core::fmt::{self, Write};

use bug_core::prelude::*;

/// Writes `decision` for cycle `seq` as one line (no newline):
/// `seq motion mode events finish tentacle`, e.g.
/// `12 arc:left:r=4038000000000000:d=3ff0000000000000 avoid_turn - - 3`.
pub fn write_decision(out: &mut impl Write, seq: u64, decision: &Decision) -> fmt::Result {
    write!(out, "{seq} ")?;
    match decision.motion {
        Motion::Stop => out.write_str("stop")?,
        Motion::Turn { angle } => write!(out, "turn:{}", Bits(angle))?,
        Motion::Straight { distance } => write!(out, "straight:{}", Bits(distance))?,
        Motion::Arc { side, radius, distance } => {
            write!(out, "arc:{}:r={}:d={}", side.name(), Bits(radius), Bits(distance))?;
        }
    }
    write!(out, " {} ", decision.mode.name())?;
    if decision.events.is_empty() {
        out.write_char('-')?;
    }
    for (i, event) in decision.events.iter().enumerate() {
        if i > 0 {
            out.write_char(',')?;
        }
        let (kind, p) = match *event {
            Event::Hit(p) => ("H", p),
            Event::Leave(p) => ("L", p),
            // A kind added to bug-core later: named, so a run that has one
            // still compares.
            _ => ("?", Point::new(f64::NAN, f64::NAN)),
        };
        write!(out, "{kind}:{}:{}", Bits(p.x), Bits(p.y))?;
    }
    let finish = decision.finish.map_or("-", Outcome::name);
    write!(out, " {finish} ")?;
    match decision.tentacle {
        Some(t) => write!(out, "{t}"),
        None => out.write_char('-'),
    }
}

/// An f64 shown as its 16 hex digits of bit pattern.
struct Bits(f64);

impl fmt::Display for Bits {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:016x}", self.0.to_bits())
    }
}

#[cfg(test)]
mod tests {
    use alloc::string::String;

    use super::*;

    #[test]
    fn a_decision_is_one_line_of_bit_patterns() {
        let mut d = Decision::new(
            Motion::Arc {
                side: Side::Left,
                radius: 24.0,
                distance: 1.0,
            },
            Mode::AvoidTurn,
        );
        d.events.push(Event::Hit(Point::new(0.5, -2.0)));
        d.tentacle = Some(3);
        let mut line = String::new();
        write_decision(&mut line, 12, &d).unwrap();
        // 24 = 1.5 * 2^4, 1 = 2^0, 0.5 = 2^-1, -2 = -(2^1): IEEE 754 by hand.
        assert_eq!(
            line,
            "12 arc:left:r=4038000000000000:d=3ff0000000000000 avoid_turn \
             H:3fe0000000000000:c000000000000000 - 3"
        );
    }
}
