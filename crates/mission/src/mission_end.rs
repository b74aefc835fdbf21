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
