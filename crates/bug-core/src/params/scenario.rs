//! [`AlgorithmKind`] (parsed from its CLI name by [`FromStr`]) and
//! [`Scenario`]: everything one run needs.

use alloc::string::String;
use core::fmt;
use core::str::FromStr;

use super::error::write_list;
use super::{ParamError, Params, Range};
use crate::collision::body_collides;
use crate::geom::{Point, Pose, distance};
use crate::map::OccupancyGrid;

/// The algorithms bugsim knows, by their CLI names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
#[non_exhaustive]
pub enum AlgorithmKind {
    /// Rotate toward the goal and drive straight; no avoidance (exercises the loop).
    GoToGoal,
    /// Polyline Bug (折线 BUG): straight lines and rotations on the spot.
    PolylineBug,
    /// Arc Bug (圆弧 BUG): car-like arcs chosen with tentacles; no turning on the spot.
    ArcBug,
    /// Bug0: follow the boundary until the way toward T is free (incomplete).
    Bug0,
    /// Bug1 (Lumelsky & Stepanov 1987): go round, leave at the closest point.
    Bug1,
    /// Bug2 (Lumelsky & Stepanov 1987): leave on the m-line closer than H.
    Bug2,
    /// DistBug (Kamon & Rivlin 1997): leave when the next hit would be closer.
    DistBug,
    /// Alg1 (Sankaranarayanan & Vidyasagar 1990): Bug2 with a memory of hit and leave points.
    Alg1,
    /// Alg2 (Sankaranarayanan & Vidyasagar 1990): least-distance leave with that memory.
    Alg2,
    /// TangentBug (Kamon, Rivlin & Rimon 1998): motion to goal along the
    /// local tangent graph of the range scan, leave when d_reach < d_followed.
    TangentBug,
}

impl AlgorithmKind {
    /// Every algorithm, in menu order.
    pub const ALL: &'static [AlgorithmKind] = &[
        AlgorithmKind::GoToGoal,
        AlgorithmKind::PolylineBug,
        AlgorithmKind::ArcBug,
        AlgorithmKind::Bug0,
        AlgorithmKind::Bug1,
        AlgorithmKind::Bug2,
        AlgorithmKind::DistBug,
        AlgorithmKind::Alg1,
        AlgorithmKind::Alg2,
        AlgorithmKind::TangentBug,
    ];

    /// The CLI name (`go-to-goal`, ...).
    pub fn name(self) -> &'static str {
        match self {
            AlgorithmKind::GoToGoal => "go-to-goal",
            AlgorithmKind::PolylineBug => "polyline-bug",
            AlgorithmKind::ArcBug => "arc-bug",
            AlgorithmKind::Bug0 => "bug0",
            AlgorithmKind::Bug1 => "bug1",
            AlgorithmKind::Bug2 => "bug2",
            AlgorithmKind::DistBug => "dist-bug",
            AlgorithmKind::Alg1 => "alg1",
            AlgorithmKind::Alg2 => "alg2",
            AlgorithmKind::TangentBug => "tangent-bug",
        }
    }

    /// One line saying what the algorithm does (menus, `--help`).
    pub fn summary(self) -> &'static str {
        match self {
            AlgorithmKind::GoToGoal => "rotate toward T and drive straight; no avoidance",
            AlgorithmKind::PolylineBug => {
                "the patent's polyline Bug: straight lines, turns on the spot, VisBug or DistBug leaves"
            }
            AlgorithmKind::ArcBug => "the patent's arc Bug: car-like arcs chosen among tentacles",
            AlgorithmKind::Bug0 => "follow the boundary until the way toward T is free (incomplete)",
            AlgorithmKind::Bug1 => "go once round the obstacle, leave at its point closest to T",
            AlgorithmKind::Bug2 => "leave where the m-line S-T is met closer to T than H",
            AlgorithmKind::DistBug => "leave when the next hit would be a step closer to T than H",
            AlgorithmKind::Alg1 => "Bug2 closer than every m-line point, turning round at remembered points",
            AlgorithmKind::Alg2 => "leave closer than every point visited, turning round at remembered points",
            AlgorithmKind::TangentBug => {
                "head for the scan's tangent point nearest T by d(X,O)+d(O,T); leave when d_reach < d_followed"
            }
        }
    }

    /// Parses a CLI name; [`FromStr`] says which names there are when it
    /// fails.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.iter().copied().find(|k| k.name() == name)
    }
}

impl FromStr for AlgorithmKind {
    type Err = UnknownAlgorithm;

    /// Parses a CLI name (`arc-bug`).
    fn from_str(name: &str) -> Result<Self, UnknownAlgorithm> {
        Self::from_name(name).ok_or_else(|| UnknownAlgorithm(name.into()))
    }
}

/// A name that is no algorithm's; the message lists every known name.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown algorithm '{0}' (known: {known})", known = KnownAlgorithms)]
pub struct UnknownAlgorithm(pub String);

/// Every algorithm's CLI name, comma separated, written straight into the
/// message.
struct KnownAlgorithms;

impl fmt::Display for KnownAlgorithms {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_list(f, AlgorithmKind::ALL.iter().map(|k| k.name()))
    }
}

/// Everything a run needs: the map, start pose, goal, parameters, algorithm
/// (the patent's initial settings).
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// The environment map.
    pub map: OccupancyGrid,
    /// Start pose S (reference point and heading).
    pub start: Pose,
    /// Goal point T.
    pub goal: Point,
    /// Run parameters.
    pub params: Params,
    /// Which algorithm drives.
    pub algorithm: AlgorithmKind,
}

impl Scenario {
    /// A scenario with an explicit goal.
    pub fn new(map: OccupancyGrid, start: Pose, goal: Point, params: Params, algorithm: AlgorithmKind) -> Self {
        Self {
            map,
            start,
            goal,
            params,
            algorithm,
        }
    }

    /// A scenario whose goal lies `params.walk_distance` ahead of the start
    /// along its heading (the patent's walk distance); fails if that leaves
    /// the map.
    pub fn with_walk(
        map: OccupancyGrid,
        start: Pose,
        params: Params,
        algorithm: AlgorithmKind,
    ) -> Result<Self, ParamError> {
        Range::Positive.check("walk_distance", params.walk_distance)?;
        let goal = start.position() + start.forward() * params.walk_distance;
        if !map.contains(goal) {
            return Err(ParamError::WalkLeavesMap {
                value: params.walk_distance,
                x: goal.x,
                y: goal.y,
            });
        }
        Ok(Self::new(map, start, goal, params, algorithm))
    }

    /// Validates parameters, then start and goal against the map.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.params.validate()?;
        if !self.start.is_finite() {
            return Err(ParamError::NotFinitePoint { field: "start" });
        }
        if !(self.goal.x.is_finite() && self.goal.y.is_finite()) {
            return Err(ParamError::NotFinitePoint { field: "goal" });
        }
        if body_collides(&self.start, &self.params.body(), &self.map) || !self.map.contains(self.start.position()) {
            return Err(ParamError::StartInObstacle {
                x: self.start.x,
                y: self.start.y,
            });
        }
        if self.map.is_occupied_at(self.goal) {
            return Err(ParamError::GoalInObstacle {
                x: self.goal.x,
                y: self.goal.y,
            });
        }
        Ok(())
    }

    /// Straight-line distance start → goal.
    pub fn straight_distance(&self) -> f64 {
        distance(self.start.position(), self.goal)
    }
}
