//! Small layout helpers shared by the figures: equal-aspect plotting areas, axis ranges with
//! padding, and pixel scales.

/// Extra horizontal and vertical margins (px) that make a plotting area of
/// `avail_w × avail_h` px show `data_w × data_h` metres at the same scale on both axes.
pub(crate) fn equal_aspect_padding(
    avail_w: f64,
    avail_h: f64,
    data_w: f64,
    data_h: f64,
) -> (f64, f64) {
    if avail_w <= 0.0 || avail_h <= 0.0 || data_w <= 0.0 || data_h <= 0.0 {
        return (0.0, 0.0);
    }
    let scale = (avail_w / data_w).min(avail_h / data_h);
    (
        (avail_w - data_w * scale).max(0.0),
        (avail_h - data_h * scale).max(0.0),
    )
}

/// `[lo, hi]` widened by `frac` of its span on each side (a unit span when degenerate).
pub(crate) fn padded(lo: f64, hi: f64, frac: f64) -> (f64, f64) {
    let span = hi - lo;
    if !(span.is_finite()) || span <= 1e-12 * lo.abs().max(1.0) {
        let d = lo.abs().max(1.0) * 0.05;
        return (lo - d, hi + d);
    }
    (lo - frac * span, hi + frac * span)
}

/// Min and max of an iterator of finite values (`None` when empty).
pub(crate) fn min_max(it: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    it.into_iter()
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

/// Number formatting for axis ticks: no trailing noise, thousands without exponent.
pub(crate) fn tick(v: &f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if !(1e-3..1e5).contains(&a) {
        format!("{v:.2e}")
    } else if a >= 100.0 {
        format!("{v:.0}")
    } else if a >= 10.0 {
        trim(format!("{v:.1}"))
    } else if a >= 1.0 {
        trim(format!("{v:.2}"))
    } else {
        trim(format!("{v:.3}"))
    }
}

fn trim(s: String) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_aspect_pads_the_long_side() {
        let (px, py) = equal_aspect_padding(1000.0, 500.0, 100.0, 100.0);
        assert_eq!((px, py), (500.0, 0.0));
        let (px, py) = equal_aspect_padding(400.0, 800.0, 200.0, 100.0);
        assert_eq!((px, py), (0.0, 600.0));
    }

    #[test]
    fn ticks_and_padding() {
        assert_eq!(tick(&250.0), "250");
        assert_eq!(tick(&12.5), "12.5");
        assert_eq!(tick(&0.25), "0.25");
        assert_eq!(tick(&3.0), "3");
        assert_eq!(padded(0.0, 10.0, 0.1), (-1.0, 11.0));
        let (a, b) = padded(5.0, 5.0, 0.1);
        assert!(a < 5.0 && b > 5.0);
        assert_eq!(min_max([3.0, f64::NAN, -1.0, 2.0]), Some((-1.0, 3.0)));
    }
}
