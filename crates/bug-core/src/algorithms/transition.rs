//! One transition type for every algorithm's state machine, and the one
//! place a state changes.
//!
//! Each state of an algorithm is a function from what the car perceives to
//! a [`Transition`]: act now and be in a given state next cycle
//! ([`Transition::Act`]), or change state and decide again within this cycle
//! ([`Transition::Enter`]). The state functions never assign the state
//! themselves; `decide` applies what they return with
//! [`Transition::apply`], the only code that writes an algorithm's state.
//! Progress counters (distance walked, angle turned) are part of a state,
//! so they too change only there.

/// What one state's logic decided: `S` the algorithm's state, `A` its
/// action (a motion with its mode, or a richer choice).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Transition<S, A> {
    /// Do `A` this cycle; the state next cycle is `S`.
    Act(A, S),
    /// Change to `S` now and decide again this cycle.
    Enter(S),
}

impl<S, A> Transition<S, A> {
    /// Writes the new state into `state` and returns the action, if any.
    pub fn apply(self, state: &mut S) -> Option<A> {
        match self {
            Transition::Act(action, next) => {
                *state = next;
                Some(action)
            }
            Transition::Enter(next) => {
                *state = next;
                None
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn apply_writes_the_state_and_returns_the_action() {
        let mut state = 0u8;
        assert_eq!(Transition::<u8, char>::Enter(1).apply(&mut state), None);
        assert_eq!(state, 1);
        assert_eq!(Transition::Act('x', 2).apply(&mut state), Some('x'));
        assert_eq!(state, 2);
    }
}
