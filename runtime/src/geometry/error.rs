//! The geometry layer's errors: what can be wrong with a pose.

use core::fmt;

/// Why a matrix is not a pose in SE(3): returned by
/// [`Se3::from_homogeneous`](crate::Se3::from_homogeneous) and
/// [`Se3::try_from_parts`](crate::Se3::try_from_parts).
///
/// Entries are indexed as in the 4 x 4 homogeneous matrix [[R, p], [0, 1]]:
/// `(row, column)` with column 3 the translation p. Values are given as
/// `f64` whatever the scalar type. The tolerance is `1e-9` for `f64` and
/// `1e-5` for `f32`.
///
/// # Example
///
/// ```
/// use screwgen::{PoseError, Se3};
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// let mirror = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0));
/// let error = Se3::try_from_parts(mirror, Vector3::zeros()).unwrap_err();
/// assert_eq!(error, PoseError::Reflection { determinant: -1.0 });
/// assert_eq!(
///     error.to_string(),
///     "rotation has determinant -1, expected +1 (it is a reflection)"
/// );
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum PoseError {
    /// An entry is NaN or infinite.
    NotFinite {
        /// Its row, 0..4.
        row: usize,
        /// Its column, 0..4 (3 is the translation).
        column: usize,
        /// The value found.
        value: f64,
    },
    /// The bottom row of a homogeneous matrix is not [0, 0, 0, 1].
    BottomRow {
        /// The row found.
        found: [f64; 4],
    },
    /// RᵀR is not the identity: the largest entry of |RᵀR − I| is above
    /// the tolerance.
    NotOrthonormal {
        /// The largest entry of |RᵀR − I|.
        deviation: f64,
        /// The tolerance it exceeds.
        tolerance: f64,
    },
    /// R is orthonormal but det R = −1: a reflection, not a rotation.
    Reflection {
        /// det R.
        determinant: f64,
    },
}

impl fmt::Display for PoseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            PoseError::NotFinite { row, column, value } => {
                if column == 3 {
                    write!(f, "translation entry {row} must be finite, found {value}")
                } else if row == 3 {
                    write!(f, "bottom-row entry {column} must be finite, found {value}")
                } else {
                    write!(f, "rotation entry ({row}, {column}) must be finite, found {value}")
                }
            }
            PoseError::BottomRow { found: [a, b, c, d] } => {
                write!(f, "bottom row must be [0, 0, 0, 1], found [{a}, {b}, {c}, {d}]")
            }
            PoseError::NotOrthonormal {
                deviation,
                tolerance,
            } => write!(
                f,
                "rotation is not orthonormal: largest entry of |RᵀR - I| is {deviation}, tolerance {tolerance}"
            ),
            PoseError::Reflection { determinant } => write!(
                f,
                "rotation has determinant {determinant}, expected +1 (it is a reflection)"
            ),
        }
    }
}

impl core::error::Error for PoseError {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::displayed;

    #[test]
    fn pose_errors_say_what_and_where() {
        let cases: [(PoseError, &str); 5] = [
            (
                PoseError::NotFinite { row: 1, column: 2, value: f64::NAN },
                "rotation entry (1, 2) must be finite, found NaN",
            ),
            (
                PoseError::NotFinite { row: 0, column: 3, value: f64::INFINITY },
                "translation entry 0 must be finite, found inf",
            ),
            (
                PoseError::BottomRow { found: [0.0, 1.0, 0.0, 1.0] },
                "bottom row must be [0, 0, 0, 1], found [0, 1, 0, 1]",
            ),
            (
                PoseError::NotOrthonormal { deviation: 0.5, tolerance: 1e-9 },
                "rotation is not orthonormal: largest entry of |RᵀR - I| is 0.5, tolerance 0.000000001",
            ),
            (
                PoseError::Reflection { determinant: -1.0 },
                "rotation has determinant -1, expected +1 (it is a reflection)",
            ),
        ];
        for (error, expected) in cases {
            assert_eq!(displayed(&error).as_str(), expected);
        }
    }
}
