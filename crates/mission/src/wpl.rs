//! MAVLink `QGC WPL 110` plain-text missions (`.waypoints`), written and
//! read.
//!
//! Layout (mission-examples README §3): header line `QGC WPL 110`, then one
//! item per line with 12 TAB-separated fields `INDEX CURRENT FRAME COMMAND
//! P1 P2 P3 P4 LAT LON ALT AUTOCONTINUE`; line 0 is the home position
//! (frame 0, command 16, AMSL altitude). We always write the home line,
//! TABs, CRLF line ends like Mission Planner and the QGC test files, no
//! comments and no blank lines (QGC rejects both), latitude/longitude with 8
//! decimals (finer than MISSION_ITEM_INT's 1e-7°) and altitudes with 6.
//! The mission end ([`crate::MissionEnd`]) is the last line: RETURN_TO_LAUNCH
//! (20) as ArduPilot's `copter_mission.txt` writes it (frame 3, every number
//! 0: an RTL has no position), LAND (21) / LOITER_UNLIM (17) at the goal in
//! frame 0 (LAND at the ground altitude there), or no line for `none`. The
//! format has no NaN, so LOITER's and LAND's yaw (param4) is 0.
//! The reader accepts LF or CRLF, a missing final newline, and tabs or
//! whitespace between fields (pymavlink and Mission Planner do).

use std::fmt::Write;

use crate::error::MissionError;
use crate::qgc_plan::{FRAME_GLOBAL, NAV_TAKEOFF, NAV_WAYPOINT};

/// `MAV_FRAME_GLOBAL_RELATIVE_ALT`: the frame of ArduPilot's RTL lines.
pub const FRAME_GLOBAL_RELATIVE_ALT: u8 = 3;
use crate::FlightPlan;

/// One line of a WPL file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WplItem {
    /// Sequence number (0 = home).
    pub index: u32,
    /// `current` flag.
    pub current: bool,
    /// `MAV_FRAME`.
    pub frame: u8,
    /// `MAV_CMD`.
    pub command: u16,
    /// param1..param4.
    pub params: [f64; 4],
    /// Latitude, degrees.
    pub lat_deg: f64,
    /// Longitude, degrees.
    pub lon_deg: f64,
    /// Altitude in the item's frame, metres.
    pub altitude_m: f64,
    /// Continue automatically.
    pub autocontinue: bool,
}

/// A parsed WPL file.
#[derive(Debug, Clone, PartialEq)]
pub struct WplFile {
    /// Format version from the header (110 or 120).
    pub version: u32,
    /// Every item line, in order.
    pub items: Vec<WplItem>,
}

/// Writes one drone's mission as `QGC WPL 110` text.
pub fn to_wpl(plan: &FlightPlan) -> Result<String, MissionError> {
    plan.validate()?;
    let mut items = vec![WplItem {
        index: 0,
        current: true,
        frame: FRAME_GLOBAL,
        command: NAV_WAYPOINT,
        params: [0.0; 4],
        lat_deg: plan.home.position.lat_deg,
        lon_deg: plan.home.position.lon_deg,
        altitude_m: plan.home.altitude_amsl_m,
        autocontinue: true,
    }];
    for (i, w) in plan.path.iter().enumerate() {
        items.push(WplItem {
            index: i as u32 + 1,
            current: false,
            frame: FRAME_GLOBAL,
            command: if i == 0 { NAV_TAKEOFF } else { NAV_WAYPOINT },
            params: [0.0; 4],
            lat_deg: w.position.lat_deg,
            lon_deg: w.position.lon_deg,
            altitude_m: w.altitude_amsl_m,
            autocontinue: true,
        });
    }
    if let Some(end) = crate::mission_end::end_item(plan) {
        let [lat_deg, lon_deg, altitude_m] = end.position.unwrap_or([0.0; 3]);
        items.push(WplItem {
            index: items.len() as u32,
            current: false,
            frame: end.wpl_frame,
            command: end.command,
            params: [0.0; 4],
            lat_deg,
            lon_deg,
            altitude_m,
            autocontinue: true,
        });
    }
    Ok(write_wpl(&WplFile {
        version: 110,
        items,
    }))
}

/// Writes a WPL document (CRLF line ends, TAB separators).
pub fn write_wpl(file: &WplFile) -> String {
    let mut out = format!("QGC WPL {}\r\n", file.version);
    for it in &file.items {
        let _ = write!(
            out,
            "{}\t{}\t{}\t{}\t{:.8}\t{:.8}\t{:.8}\t{:.8}\t{:.8}\t{:.8}\t{:.6}\t{}\r\n",
            it.index,
            u8::from(it.current),
            it.frame,
            it.command,
            it.params[0],
            it.params[1],
            it.params[2],
            it.params[3],
            it.lat_deg,
            it.lon_deg,
            it.altitude_m,
            u8::from(it.autocontinue)
        );
    }
    out
}

/// Parses WPL text; `source_name` names the input in errors.
pub fn parse_wpl(text: &str, source_name: &str) -> Result<WplFile, MissionError> {
    let err = |line: usize, message: String| MissionError::Parse {
        source_name: source_name.to_string(),
        line,
        message,
    };
    let mut lines = text.split('\n').map(|l| l.strip_suffix('\r').unwrap_or(l));
    let header = lines.next().unwrap_or("");
    let tokens: Vec<&str> = header.split(' ').collect();
    let version = match tokens.as_slice() {
        ["QGC", "WPL", v] => v
            .parse::<u32>()
            .ok()
            .filter(|v| *v == 110 || *v == 120)
            .ok_or_else(|| err(1, format!("unsupported version {v:?}; expected 110 or 120")))?,
        _ => {
            return Err(err(
                1,
                format!("header is {header:?}; expected \"QGC WPL 110\""),
            ))
        }
    };
    let mut items = Vec::new();
    for (k, line) in lines.enumerate() {
        let line_no = k + 2;
        if line.trim().is_empty() {
            continue;
        }
        let fields: Vec<&str> = if line.contains('\t') {
            line.split('\t').collect()
        } else {
            line.split_whitespace().collect()
        };
        if fields.len() != 12 {
            return Err(err(
                line_no,
                format!("{} fields; expected 12 TAB-separated fields", fields.len()),
            ));
        }
        let num = |i: usize, what: &str| -> Result<f64, MissionError> {
            fields[i].trim().parse::<f64>().map_err(|_| {
                err(
                    line_no,
                    format!(
                        "column {} ({what}) is {:?}; expected a number",
                        i + 1,
                        fields[i]
                    ),
                )
            })
        };
        let int = |i: usize, what: &str| -> Result<u32, MissionError> {
            fields[i].trim().parse::<u32>().map_err(|_| {
                err(
                    line_no,
                    format!(
                        "column {} ({what}) is {:?}; expected a whole number",
                        i + 1,
                        fields[i]
                    ),
                )
            })
        };
        let frame = int(2, "frame")?;
        let command = int(3, "command")?;
        items.push(WplItem {
            index: int(0, "index")?,
            current: int(1, "current")? != 0,
            frame: u8::try_from(frame)
                .map_err(|_| err(line_no, format!("frame {frame} is out of range")))?,
            command: u16::try_from(command)
                .map_err(|_| err(line_no, format!("command {command} is out of range")))?,
            params: [
                num(4, "param1")?,
                num(5, "param2")?,
                num(6, "param3")?,
                num(7, "param4")?,
            ],
            lat_deg: num(8, "latitude")?,
            lon_deg: num(9, "longitude")?,
            altitude_m: num(10, "altitude")?,
            autocontinue: int(11, "autocontinue")? != 0,
        });
    }
    Ok(WplFile { version, items })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn written_file_parses_back() {
        let plan = crate::fixture::plan();
        let text = to_wpl(&plan).unwrap();
        assert!(text.starts_with("QGC WPL 110\r\n0\t1\t0\t16\t"));
        let back = parse_wpl(&text, "fixture").unwrap();
        assert_eq!(back.items.len(), 5);
        assert_eq!(
            (
                back.items[4].index,
                back.items[4].frame,
                back.items[4].command
            ),
            (4, FRAME_GLOBAL_RELATIVE_ALT, 20)
        );
        assert_eq!(back.items[1].command, NAV_TAKEOFF);
        assert_eq!(back.items[3].altitude_m, 355.0);
        assert_eq!(back.items[2].lat_deg, -10.495);
    }

    #[test]
    fn land_loiter_and_none_end_lines() {
        let mut plan = crate::fixture::plan();
        plan.end = crate::MissionEnd::Land;
        let back = parse_wpl(&to_wpl(&plan).unwrap(), "f").unwrap();
        let land = back.items[4];
        assert_eq!((land.command, land.frame), (21, FRAME_GLOBAL));
        assert_eq!(
            (land.lat_deg, land.lon_deg, land.altitude_m),
            (-10.49, 105.63, 205.0)
        );
        plan.end = crate::MissionEnd::Loiter;
        let back = parse_wpl(&to_wpl(&plan).unwrap(), "f").unwrap();
        assert_eq!(
            (back.items[4].command, back.items[4].altitude_m),
            (17, 355.0)
        );
        plan.end = crate::MissionEnd::None;
        let back = parse_wpl(&to_wpl(&plan).unwrap(), "f").unwrap();
        assert_eq!(back.items.len(), 4);
        assert_eq!(back.items[3].command, NAV_WAYPOINT);
    }

    #[test]
    fn errors_name_line_and_column() {
        let e = parse_wpl(
            "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\tx\t1\t2\t1\n",
            "m.txt",
        )
        .unwrap_err();
        assert_eq!(
            e.to_string(),
            "m.txt: line 2: column 9 (latitude) is \"x\"; expected a number"
        );
        let e = parse_wpl("QGC WPL 110\n0\t1\t0\n", "m.txt").unwrap_err();
        assert!(e.to_string().contains("line 2: 3 fields"));
        assert!(parse_wpl("QGC WPL 999\n", "m").is_err());
        assert!(parse_wpl("", "m").is_err());
    }
}
