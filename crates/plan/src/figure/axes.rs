//! Scales along the map's bounds: round tick values in map units.

/// Tick values between `lo` and `hi` (both included when round), 1, 2 or 5 × 10^k apart,
/// at most `max_count` intervals over the span; with the decimals their labels need.
pub(super) struct Ticks {
    /// The values, increasing.
    pub values: Vec<f64>,
    decimals: usize,
}

impl Ticks {
    /// Ticks over `[lo, hi]`; none for an empty or non-finite span.
    pub(super) fn new(lo: f64, hi: f64, max_count: usize) -> Self {
        let span = hi - lo;
        let none = Ticks {
            values: Vec::new(),
            decimals: 0,
        };
        if !(span.is_finite() && span > 0.0) || max_count == 0 {
            return none;
        }
        let raw = span / max_count as f64;
        let magnitude = 10f64.powf(raw.log10().floor());
        let Some(step) = [1.0, 2.0, 5.0, 10.0]
            .into_iter()
            .map(|m| m * magnitude)
            .find(|&s| s >= raw * (1.0 - 1e-12))
        else {
            return none;
        };
        // Tolerate rounding in lo / step so that a bound on a tick gets it.
        let first = (lo / step - 1e-9).ceil();
        let last = (hi / step + 1e-9).floor();
        let count = last - first + 1.0;
        if !(count.is_finite() && (1.0..=(max_count as f64 + 1.0)).contains(&count)) {
            return none;
        }
        Ticks {
            values: (0..count as usize)
                .map(|k| (first + k as f64) * step)
                .collect(),
            decimals: (-step.log10().floor()).max(0.0) as usize,
        }
    }

    /// The label of tick value `v`: no trailing zeros, no "-0".
    pub(super) fn label(&self, v: f64) -> String {
        let text = format!("{v:.*}", self.decimals);
        let text = if text.contains('.') {
            text.trim_end_matches('0').trim_end_matches('.')
        } else {
            &text
        };
        if text == "-0" { "0" } else { text }.to_owned()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(lo: f64, hi: f64, n: usize) -> Vec<String> {
        let t = Ticks::new(lo, hi, n);
        t.values.iter().map(|&v| t.label(v)).collect()
    }

    #[test]
    fn round_steps_cover_the_span() {
        assert_eq!(
            labels(0.0, 360.0, 10),
            ["0", "50", "100", "150", "200", "250", "300", "350"]
        );
        assert_eq!(labels(0.0, 1.0, 4), ["0", "0.5", "1"]);
        assert_eq!(
            labels(-0.3, 0.3, 6),
            ["-0.3", "-0.2", "-0.1", "0", "0.1", "0.2", "0.3"]
        );
        assert_eq!(
            labels(1e6, 1e6 + 20.0, 2),
            ["1000000", "1000010", "1000020"]
        );
        assert!(labels(1.0, 1.0, 5).is_empty());
        assert!(labels(0.0, f64::INFINITY, 5).is_empty());
    }
}
