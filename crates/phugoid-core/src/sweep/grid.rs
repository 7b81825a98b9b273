//! Axes (linear or logarithmic grids of one parameter) and their cartesian product.

use super::{Parameter, SweepError};

/// One swept parameter: `steps` values from `from` to `to` (both included), evenly spaced, or evenly
/// spaced in logarithm when `log` is set.
///
/// `steps` counts points, not intervals: `steps = 1` is the single value `from`. A log axis needs both
/// bounds nonzero and of the same sign (a negative log axis, e.g. `cm_alpha` from -0.01 to -10, is spaced
/// evenly in `ln|x|`). `from > to` is allowed (the sweep runs downwards).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Axis {
    /// What is swept.
    #[cfg_attr(feature = "serde", serde(with = "parameter_name"))]
    pub parameter: Parameter,
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of values (>= 1).
    pub steps: usize,
    /// Logarithmic spacing.
    pub log: bool,
}

#[cfg(feature = "serde")]
mod parameter_name {
    use super::Parameter;
    use serde::{Deserialize, Deserializer, Serializer};
    pub fn serialize<S: Serializer>(p: &Parameter, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(p.name())
    }
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Parameter, D::Error> {
        let name = String::deserialize(d)?;
        name.parse().map_err(serde::de::Error::custom)
    }
}

impl Axis {
    /// A validated axis.
    pub fn new(
        parameter: Parameter,
        from: f64,
        to: f64,
        steps: usize,
        log: bool,
    ) -> Result<Self, SweepError> {
        let axis = Self {
            parameter,
            from,
            to,
            steps,
            log,
        };
        axis.validate()?;
        Ok(axis)
    }

    /// A validated linear axis.
    pub fn linear(
        parameter: Parameter,
        from: f64,
        to: f64,
        steps: usize,
    ) -> Result<Self, SweepError> {
        Self::new(parameter, from, to, steps, false)
    }

    /// A validated logarithmic axis.
    pub fn log(parameter: Parameter, from: f64, to: f64, steps: usize) -> Result<Self, SweepError> {
        Self::new(parameter, from, to, steps, true)
    }

    /// `steps >= 1`, finite bounds; for a log axis both bounds nonzero and of the same sign.
    pub fn validate(&self) -> Result<(), SweepError> {
        let err = |field: &'static str, value: f64, expected: &'static str| SweepError::Axis {
            parameter: self.parameter,
            field,
            value,
            expected,
        };
        if self.steps == 0 {
            return Err(err("steps", 0.0, "at least 1"));
        }
        if !self.from.is_finite() {
            return Err(err("from", self.from, "a finite number"));
        }
        if !self.to.is_finite() {
            return Err(err("to", self.to, "a finite number"));
        }
        if self.log {
            if self.from == 0.0 {
                return Err(err("from", self.from, "nonzero on a log axis"));
            }
            if self.to == 0.0 || self.to.signum() != self.from.signum() {
                return Err(err(
                    "to",
                    self.to,
                    "nonzero and of the same sign as `from` on a log axis",
                ));
            }
        }
        Ok(())
    }

    /// The `i`-th value (`0 <= i < steps`); the ends are exactly `from` and `to`.
    pub fn value(&self, i: usize) -> f64 {
        if self.steps <= 1 || i == 0 {
            return self.from;
        }
        if i + 1 >= self.steps {
            return self.to;
        }
        let t = i as f64 / (self.steps - 1) as f64;
        if self.log {
            let (a, b) = (self.from.abs().ln(), self.to.abs().ln());
            self.from.signum() * (a + (b - a) * t).exp()
        } else {
            self.from + (self.to - self.from) * t
        }
    }

    /// Every value in order.
    pub fn values(&self) -> Vec<f64> {
        (0..self.steps).map(|i| self.value(i)).collect()
    }

    /// The value at fraction `t` in `[0, 1]` of the axis, on the axis' own spacing (used by refinement).
    pub fn interpolate(&self, t: f64) -> f64 {
        if self.log {
            let (a, b) = (self.from.abs().ln(), self.to.abs().ln());
            self.from.signum() * (a + (b - a) * t).exp()
        } else {
            self.from + (self.to - self.from) * t
        }
    }
}

/// The cartesian product of axes. Point `index` enumerates the first axis slowest (as nested loops with
/// the first axis outermost): the last axis varies fastest.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    axes: Vec<Axis>,
    len: usize,
}

impl Grid {
    /// The largest grid accepted: 10^9 points. A table in memory is limited further, see
    /// [`super::MAX_TABLE_POINTS`]; larger grids are evaluated in chunks.
    pub const MAX_POINTS: usize = 1_000_000_000;

    /// A grid of at least one axis; every axis valid, no parameter twice, no two that set the same
    /// input (`density`/`altitude`, `mass`/`weight`, `cd`/`lift_to_drag`), at most [`Grid::MAX_POINTS`].
    pub fn new(axes: Vec<Axis>) -> Result<Self, SweepError> {
        if axes.is_empty() {
            return Err(SweepError::NoAxes);
        }
        let mut points: u128 = 1;
        for (i, axis) in axes.iter().enumerate() {
            axis.validate()?;
            for other in &axes[..i] {
                if other.parameter == axis.parameter {
                    return Err(SweepError::DuplicateParameter(axis.parameter));
                }
                if other.parameter.conflicts_with(axis.parameter) {
                    return Err(SweepError::Conflict(other.parameter, axis.parameter));
                }
            }
            points = points.saturating_mul(axis.steps as u128);
        }
        if points > Self::MAX_POINTS as u128 {
            return Err(SweepError::TooManyPoints {
                points,
                limit: Self::MAX_POINTS,
            });
        }
        Ok(Self {
            axes,
            len: points as usize,
        })
    }

    /// The axes.
    pub fn axes(&self) -> &[Axis] {
        &self.axes
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Never true (a grid has at least one point); for clippy's `len_without_is_empty`.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The index on each axis of point `index`, last axis fastest.
    pub fn indices(&self, mut index: usize) -> Vec<usize> {
        let mut out = vec![0; self.axes.len()];
        for (k, axis) in self.axes.iter().enumerate().rev() {
            out[k] = index % axis.steps;
            index /= axis.steps;
        }
        out
    }

    /// The parameter values of point `index` written into `out` (one per axis, in axis order), without
    /// allocating.
    pub fn point_into(&self, mut index: usize, out: &mut [f64]) {
        for (axis, value) in self.axes.iter().zip(out.iter_mut()).rev() {
            *value = axis.value(index % axis.steps);
            index /= axis.steps;
        }
    }

    /// The values each axis takes over the points of `range`, computed once (a log axis' value costs two
    /// logarithms and an exponential), for [`AxisValues::point_into`].
    pub(crate) fn values_over(&self, range: &std::ops::Range<usize>) -> AxisValues {
        let mut stride = 1;
        let mut axes = Vec::with_capacity(self.axes.len());
        for axis in self.axes.iter().rev() {
            // Point p is at position p / stride of this axis' repeated sequence of values.
            let first = range.start / stride;
            let last = range.end.saturating_sub(1).max(range.start) / stride;
            // Every value of the axis once where the range wraps around it, else the positions it covers.
            let (first, values) = if last - first + 1 >= axis.steps {
                (None, axis.values())
            } else {
                let values = (first..=last).map(|q| axis.value(q % axis.steps)).collect();
                (Some(first), values)
            };
            axes.push((stride, first, values));
            stride *= axis.steps;
        }
        axes.reverse();
        AxisValues { axes }
    }

    /// The parameter values of point `index`, in axis order.
    pub fn point(&self, index: usize) -> Vec<f64> {
        self.indices(index)
            .into_iter()
            .zip(&self.axes)
            .map(|(i, axis)| axis.value(i))
            .collect()
    }
}

/// The values of a grid's axes over a range of points ([`Grid::values_over`]): for each axis its stride
/// (the points of the axes after it) and either all its values (`None`) or the first position of the
/// range and the values from there.
pub(crate) struct AxisValues {
    axes: Vec<(usize, Option<usize>, Vec<f64>)>,
}

impl AxisValues {
    /// [`Grid::point_into`] for a point of the range the values were taken over.
    pub(crate) fn point_into(&self, index: usize, out: &mut [f64]) {
        for ((stride, first, values), value) in self.axes.iter().zip(out.iter_mut()) {
            let q = index / stride;
            *value = match first {
                Some(first) => values[q - first],
                None => values[q % values.len()],
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{Axis, Grid};
    use crate::sweep::Parameter;

    #[test]
    fn values_over_a_range_are_the_grid_points_bit_for_bit() {
        let grid = Grid::new(vec![
            Axis::log(Parameter::Iyy, 1000.0, 100_000.0, 7).unwrap(),
            Axis::linear(Parameter::Airspeed, 30.0, 90.0, 5).unwrap(),
            Axis::log(Parameter::CmAlpha, -0.01, -10.0, 3).unwrap(),
        ])
        .unwrap();
        let mut want = [0.0; 3];
        let mut got = [0.0; 3];
        for range in [
            0..grid.len(),
            0..1,
            4..5,
            2..17,
            14..15,
            29..71,
            100..grid.len(),
        ] {
            let values = grid.values_over(&range);
            for i in range {
                grid.point_into(i, &mut want);
                values.point_into(i, &mut got);
                assert_eq!(want.map(f64::to_bits), got.map(f64::to_bits), "point {i}");
            }
        }
    }
}
