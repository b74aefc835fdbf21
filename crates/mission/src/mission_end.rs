//! What a drone does after the goal: the scenario's `[mission] end` (issue #17, "Mission end").
//!
//! Each value maps to one final mission item (MAVLink `common.xml`; the item layouts of
//! `shared/data/mission-examples/README.md` §4) and to one DJI WPML `finishAction`:
//!
//! | `end` | `.plan` / `.waypoints` item | DJI `finishAction` |
//! |---|---|---|
//! | `rtl` (default) | `MAV_CMD_NAV_RETURN_TO_LAUNCH` (20), no position | `goHome` |
//! | `land` | `MAV_CMD_NAV_LAND` (21) at the goal, altitude = ground there (AMSL) | `autoLand` |
//! | `loiter` | `MAV_CMD_NAV_LOITER_UNLIM` (17) at the goal and its flight altitude | `noAction` (the aircraft hovers at the last waypoint) |
//! | `none` | no item: the autopilot's own end-of-mission behaviour (PX4 and ArduCopter hold) | `noAction` |

use crate::error::MissionError;

/// What the drone does once it reaches the goal.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum MissionEnd {
    /// Return to the launch point (`MAV_CMD_NAV_RETURN_TO_LAUNCH`): the usual safe choice.
    #[default]
    Rtl,
    /// Land at the goal (`MAV_CMD_NAV_LAND`).
    Land,
    /// Hold over the goal until the pilot takes over (`MAV_CMD_NAV_LOITER_UNLIM`).
    Loiter,
    /// No final item.
    None,
}

impl MissionEnd {
    /// Every value's name, as written in a scenario file.
    pub const NAMES: [&'static str; 4] = ["rtl", "land", "loiter", "none"];

    /// The value named `name` (exact, lower case), if any.
    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "rtl" => Some(Self::Rtl),
            "land" => Some(Self::Land),
            "loiter" => Some(Self::Loiter),
            "none" => Some(Self::None),
            _ => None,
        }
    }

    /// The name as written in a scenario file.
    pub fn name(self) -> &'static str {
        match self {
            Self::Rtl => "rtl",
            Self::Land => "land",
            Self::Loiter => "loiter",
            Self::None => "none",
        }
    }

    /// A short human description (KML, summaries).
    pub fn describe(self) -> &'static str {
        match self {
            Self::Rtl => "return to launch",
            Self::Land => "land at the goal",
            Self::Loiter => "loiter over the goal",
            Self::None => "no end action (the autopilot holds at the goal)",
        }
    }

    /// The MAVLink command of the final item, `None` for [`MissionEnd::None`].
    pub fn mav_cmd(self) -> Option<u16> {
        match self {
            Self::Rtl => Some(NAV_RETURN_TO_LAUNCH),
            Self::Land => Some(NAV_LAND),
            Self::Loiter => Some(NAV_LOITER_UNLIM),
            Self::None => None,
        }
    }

    /// DJI WPML `wpml:finishAction`.
    pub fn dji_finish_action(self) -> &'static str {
        match self {
            Self::Rtl => "goHome",
            Self::Land => "autoLand",
            Self::Loiter | Self::None => "noAction",
        }
    }
}

impl std::str::FromStr for MissionEnd {
    type Err = MissionError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::parse(s).ok_or_else(|| MissionError::InvalidValue {
            field: "mission end".into(),
            value: format!("{s:?}"),
            expected: format!("one of {}", Self::NAMES.join(", ")),
        })
    }
}

/// The final mission item of a flight plan, as both MAVLink writers ([`crate::qgc_plan`],
/// [`crate::wpl`]) and the report page's download write it: one definition of the table above.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EndItem {
    /// MAVLink command (20, 21 or 17).
    pub command: u16,
    /// `MAV_FRAME` of the item in a `.plan` (`GLOBAL` with a position, `MISSION` without).
    pub plan_frame: u8,
    /// `MAV_FRAME` of the item in a `.waypoints` file (`GLOBAL` with a position,
    /// `GLOBAL_RELATIVE_ALT` without, as ArduPilot's files write RETURN_TO_LAUNCH).
    pub wpl_frame: u8,
    /// `[lat_deg, lon_deg, altitude_amsl_m]`: the goal with the ground's height (land) or the
    /// flight altitude (loiter); `None` for return to launch.
    pub position: Option<[f64; 3]>,
}

/// The final item of `plan` (its [`MissionEnd`] at its goal), `None` for [`MissionEnd::None`]
/// or a plan without waypoints.
pub fn end_item(plan: &crate::FlightPlan) -> Option<EndItem> {
    let goal = plan.path.last()?;
    let command = plan.end.mav_cmd()?;
    let at = |alt: f64| Some([goal.position.lat_deg, goal.position.lon_deg, alt]);
    let position = match plan.end {
        MissionEnd::Land => at(plan.goal_ground_amsl_m),
        MissionEnd::Loiter => at(goal.altitude_amsl_m),
        MissionEnd::Rtl | MissionEnd::None => None,
    };
    let (plan_frame, wpl_frame) = match position {
        Some(_) => (crate::qgc_plan::FRAME_GLOBAL, crate::qgc_plan::FRAME_GLOBAL),
        None => (
            crate::qgc_plan::FRAME_MISSION,
            crate::wpl::FRAME_GLOBAL_RELATIVE_ALT,
        ),
    };
    Some(EndItem {
        command,
        plan_frame,
        wpl_frame,
        position,
    })
}

/// `MAV_CMD_NAV_LOITER_UNLIM`.
pub const NAV_LOITER_UNLIM: u16 = 17;
/// `MAV_CMD_NAV_RETURN_TO_LAUNCH`.
pub const NAV_RETURN_TO_LAUNCH: u16 = 20;
/// `MAV_CMD_NAV_LAND`.
pub const NAV_LAND: u16 = 21;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_default_is_rtl() {
        for name in MissionEnd::NAMES {
            assert_eq!(MissionEnd::parse(name).unwrap().name(), name);
        }
        assert_eq!(MissionEnd::default(), MissionEnd::Rtl);
        assert!(MissionEnd::parse("RTL").is_none());
        let e = "hover".parse::<MissionEnd>().unwrap_err().to_string();
        assert!(
            e.contains("\"hover\"") && e.contains("rtl, land, loiter, none"),
            "{e}"
        );
        assert_eq!(MissionEnd::Land.mav_cmd(), Some(21));
        assert_eq!(MissionEnd::None.mav_cmd(), None);
        assert_eq!(MissionEnd::Rtl.dji_finish_action(), "goHome");
    }
}
