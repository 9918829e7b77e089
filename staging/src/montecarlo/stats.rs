//! Summary statistics and a fixed-range histogram, accumulated per chunk and merged in chunk
//! order so a run's numbers do not depend on how chunks were spread over threads.

/// Summary statistics of a Monte Carlo sample of Delta-V, m/s.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Summary {
    /// Number of samples.
    pub samples: u64,
    /// Sample mean, m/s.
    #[cfg_attr(feature = "serde", serde(rename = "mean_m_s"))]
    pub mean: f64,
    /// Sample standard deviation (n - 1 denominator), m/s.
    #[cfg_attr(feature = "serde", serde(rename = "std_dev_m_s"))]
    pub std_dev: f64,
    /// Smallest sample, m/s.
    #[cfg_attr(feature = "serde", serde(rename = "min_m_s"))]
    pub min: f64,
    /// Largest sample, m/s.
    #[cfg_attr(feature = "serde", serde(rename = "max_m_s"))]
    pub max: f64,
}

impl Summary {
    /// Standard error of the mean, `std_dev / sqrt(n)`, m/s.
    pub fn standard_error(&self) -> f64 {
        self.std_dev / (self.samples as f64).sqrt()
    }
}

/// Histogram over `[lower, upper)` with equal bins; samples outside are counted apart.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Histogram {
    /// Lower edge of the first bin, m/s.
    #[cfg_attr(feature = "serde", serde(rename = "lower_m_s"))]
    pub lower: f64,
    /// Upper edge of the last bin, m/s.
    #[cfg_attr(feature = "serde", serde(rename = "upper_m_s"))]
    pub upper: f64,
    /// Samples per bin.
    pub counts: Vec<u64>,
    /// Samples below `lower`.
    pub below: u64,
    /// Samples at or above `upper`.
    pub above: u64,
}

impl Histogram {
    pub(crate) fn empty(lower: f64, upper: f64, bins: usize) -> Self {
        Self { lower, upper, counts: vec![0; bins], below: 0, above: 0 }
    }

    /// Width of one bin, m/s.
    pub fn bin_width(&self) -> f64 {
        (self.upper - self.lower) / self.counts.len() as f64
    }

    /// Centre of every bin, m/s.
    pub fn bin_centers(&self) -> Vec<f64> {
        let w = self.bin_width();
        (0..self.counts.len()).map(|i| self.lower + (i as f64 + 0.5) * w).collect()
    }

    /// Probability density per bin (1/(m/s)), normalised by all samples including outliers, so
    /// it integrates to the in-range fraction.
    pub fn density(&self) -> Vec<f64> {
        let total = self.counts.iter().sum::<u64>() + self.below + self.above;
        let norm = 1.0 / (total.max(1) as f64 * self.bin_width());
        self.counts.iter().map(|&c| c as f64 * norm).collect()
    }

    #[inline]
    fn add(&mut self, x: f64, inv_width: f64) {
        if x < self.lower {
            self.below += 1;
        } else {
            let i = ((x - self.lower) * inv_width) as usize;
            match self.counts.get_mut(i) {
                Some(c) => *c += 1,
                None => self.above += 1,
            }
        }
    }

    fn merge(&mut self, other: &Histogram) {
        for (a, b) in self.counts.iter_mut().zip(&other.counts) {
            *a += b;
        }
        self.below += other.below;
        self.above += other.above;
    }
}

/// Running sums of one chunk: shifted moments (shift = a reference value near the mean, which
/// keeps the variance free of cancellation), extremes, histogram and success count.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub(crate) struct Accumulator {
    #[cfg_attr(feature = "serde", serde(rename = "shift_m_s"))]
    pub(crate) shift: f64,
    n: u64,
    #[cfg_attr(feature = "serde", serde(rename = "sum_m_s"))]
    sum: f64,
    #[cfg_attr(feature = "serde", serde(rename = "sum_sq_m2_s2"))]
    sum_sq: f64,
    #[cfg_attr(feature = "serde", serde(rename = "min_m_s"))]
    min: f64,
    #[cfg_attr(feature = "serde", serde(rename = "max_m_s"))]
    max: f64,
    #[cfg_attr(feature = "serde", serde(rename = "threshold_m_s"))]
    pub(crate) threshold: f64,
    successes: u64,
    #[cfg_attr(feature = "serde", serde(rename = "inv_width_s_per_m"))]
    inv_width: f64,
    pub(crate) histogram: Histogram,
}

impl Accumulator {
    pub(crate) fn new(shift: f64, threshold: f64, histogram: Histogram) -> Self {
        let inv_width = 1.0 / histogram.bin_width();
        Self {
            shift,
            n: 0,
            sum: 0.0,
            sum_sq: 0.0,
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
            threshold,
            successes: 0,
            inv_width,
            histogram,
        }
    }

    #[inline]
    pub(crate) fn add(&mut self, x: f64) {
        let d = x - self.shift;
        self.n += 1;
        self.sum += d;
        self.sum_sq += d * d;
        self.min = self.min.min(x);
        self.max = self.max.max(x);
        self.successes += u64::from(x >= self.threshold);
        self.histogram.add(x, self.inv_width);
    }

    /// Adds `other` (a later chunk) to `self`.
    pub(crate) fn merge(&mut self, other: &Accumulator) {
        self.n += other.n;
        self.sum += other.sum;
        self.sum_sq += other.sum_sq;
        self.min = self.min.min(other.min);
        self.max = self.max.max(other.max);
        self.successes += other.successes;
        self.histogram.merge(&other.histogram);
    }

    pub(crate) fn finish(self) -> (Summary, Histogram, u64) {
        let n = self.n as f64;
        let mean_d = self.sum / n;
        let var = if self.n > 1 { (self.sum_sq - n * mean_d * mean_d) / (n - 1.0) } else { 0.0 };
        (
            Summary {
                samples: self.n,
                mean: self.shift + mean_d,
                std_dev: var.max(0.0).sqrt(),
                min: self.min,
                max: self.max,
            },
            self.histogram,
            self.successes,
        )
    }
}
