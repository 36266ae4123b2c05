//! The order statistics of the study: quantiles by linear interpolation
//! and the five numbers of a box plot with Tukey's whiskers.
//!
//! Quantile `q` of `n` sorted values `v[0..n]` is taken at the fractional
//! index `h = (n − 1)·q`: `v[⌊h⌋] + (h − ⌊h⌋)·(v[⌊h⌋ + 1] − v[⌊h⌋])`
//! (Hyndman & Fan's type 7, the default of NumPy and R). So the median of
//! an even count is the mean of the two middle values. `bugsim batch`'s
//! summary uses nearest rank instead; on few values the two can differ.

/// `values` without the non-finite ones, sorted ascending.
pub fn sorted_finite(values: &[f64]) -> Vec<f64> {
    let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    v.sort_by(f64::total_cmp);
    v
}

/// Quantile `q` in [0, 1] of the ascending `sorted` (module documentation);
/// `None` for no values.
pub fn quantile(sorted: &[f64], q: f64) -> Option<f64> {
    let last = sorted.len().checked_sub(1)?;
    let h = last as f64 * q.clamp(0.0, 1.0);
    let below = (h.floor() as usize).min(last);
    let above = (below + 1).min(last);
    Some(sorted[below] + (h - below as f64) * (sorted[above] - sorted[below]))
}

/// The statistics one box of a box plot draws.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxStats {
    /// How many values.
    pub count: usize,
    /// First quartile (the box's bottom).
    pub q1: f64,
    /// Median (the line across the box).
    pub median: f64,
    /// Third quartile (the box's top).
    pub q3: f64,
    /// The smallest value at or above `q1 − 1.5·IQR`, or `q1` if that is
    /// lower (lower whisker end).
    pub low_whisker: f64,
    /// The largest value at or below `q3 + 1.5·IQR`, or `q3` if that is
    /// higher (upper whisker end).
    pub high_whisker: f64,
    /// The values beyond the whiskers, ascending (drawn as dots).
    pub outliers: Vec<f64>,
}

/// The box of the finite `values` (any order), with Tukey's whiskers: each
/// reaches the most extreme value within 1.5 interquartile ranges of the
/// box. `None` when no value is finite.
pub fn box_stats(values: &[f64]) -> Option<BoxStats> {
    let v = sorted_finite(values);
    let (q1, median, q3) = (quantile(&v, 0.25)?, quantile(&v, 0.5)?, quantile(&v, 0.75)?);
    let reach = 1.5 * (q3 - q1);
    let inside = |x: &&f64| **x >= q1 - reach && **x <= q3 + reach;
    // An interpolated quartile can lie between a value inside the fence and
    // one beyond it; the whisker then ends at the box, not inside it.
    let low_whisker = v.iter().find(inside).copied().unwrap_or(q1).min(q1);
    let high_whisker = v.iter().rev().find(inside).copied().unwrap_or(q3).max(q3);
    let outliers = v.iter().copied().filter(|x| !inside(&x)).collect();
    Some(BoxStats {
        count: v.len(),
        q1,
        median,
        q3,
        low_whisker,
        high_whisker,
        outliers,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_median_of_an_even_count_is_the_mean_of_the_middle_two() {
        // [1, 2, 3, 4]: h = 3 · 0.5 = 1.5 → 2 + 0.5 · (3 − 2) = 2.5.
        assert_eq!(quantile(&[1.0, 2.0, 3.0, 4.0], 0.5), Some(2.5));
        // h = 3 · 0.9 = 2.7 → 3 + 0.7 · (4 − 3) = 3.7.
        let p90 = quantile(&[1.0, 2.0, 3.0, 4.0], 0.9).expect("some");
        assert!((p90 - 3.7).abs() < 1e-12, "{p90}");
        // [10, 20, 30]: h = 2 · 0.25 = 0.5 → 10 + 0.5 · 10 = 15.
        assert_eq!(quantile(&[10.0, 20.0, 30.0], 0.25), Some(15.0));
    }

    #[test]
    fn the_ends_are_the_extremes_and_one_value_is_every_quantile() {
        // h = 0 → v[0]; h = n − 1 → v[n − 1].
        assert_eq!(quantile(&[1.0, 5.0, 9.0], 0.0), Some(1.0));
        assert_eq!(quantile(&[1.0, 5.0, 9.0], 1.0), Some(9.0));
        assert_eq!(quantile(&[7.0], 0.9), Some(7.0));
    }

    #[test]
    fn no_values_give_no_quantile_and_no_box() {
        assert_eq!(quantile(&[], 0.5), None);
        assert_eq!(box_stats(&[]), None);
        assert_eq!(box_stats(&[f64::NAN, f64::INFINITY]), None);
    }

    #[test]
    fn a_far_value_is_an_outlier_and_the_whisker_stops_short_of_it() {
        // Sorted [1, 2, 3, 4, 100]: h = 4q, so Q1 = v[1] = 2, median = v[2] =
        // 3, Q3 = v[3] = 4; IQR 2, fences 2 − 3 = −1 and 4 + 3 = 7: whiskers
        // at 1 and 4, 100 beyond.
        let b = box_stats(&[100.0, 3.0, 1.0, 4.0, 2.0]).expect("a box");
        assert_eq!(
            b,
            BoxStats {
                count: 5,
                q1: 2.0,
                median: 3.0,
                q3: 4.0,
                low_whisker: 1.0,
                high_whisker: 4.0,
                outliers: vec![100.0],
            }
        );
    }

    #[test]
    fn a_whisker_never_ends_inside_the_box() {
        // [1, 1, 1, 1, 1, 1, 5, 5]: h = 7q. Q1 at h 1.75 = 1; Q3 at h 5.25 =
        // v[5] + 0.25 · (v[6] − v[5]) = 1 + 0.25 · 4 = 2; IQR 1, upper fence
        // 3.5. The largest value within it is 1, below Q3: the whisker
        // stops at the box's top, 2, and both 5s are beyond.
        let b = box_stats(&[1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 5.0, 5.0]).expect("a box");
        assert_eq!((b.q1, b.median, b.q3), (1.0, 1.0, 2.0));
        assert_eq!((b.low_whisker, b.high_whisker), (1.0, 2.0));
        assert_eq!(b.outliers, vec![5.0, 5.0]);
    }

    #[test]
    fn without_outliers_the_whiskers_are_the_min_and_max() {
        // [1, 2, 3, 4]: Q1 = 1.75 (h 0.75), Q3 = 3.25 (h 2.25), IQR 1.5,
        // fences −0.5 and 5.5: every value inside.
        let b = box_stats(&[4.0, 1.0, 3.0, 2.0]).expect("a box");
        assert_eq!((b.q1, b.median, b.q3), (1.75, 2.5, 3.25));
        assert_eq!((b.low_whisker, b.high_whisker), (1.0, 4.0));
        assert!(b.outliers.is_empty());
    }
}
