//! A matrix of scalars, row by row: the value of a motion's rotation matrix or homogeneous
//! matrix, and the language's `[[…], …]`.

use crate::error::{Error, Result};

/// A `rows × cols` matrix, row-major, acting on column vectors (entry `(i, j)` is row `i`,
/// column `j`). Every row has `cols` entries; a matrix has at least one row and one column.
///
/// The geometry's functions return fixed-size arrays ([`Matrix3`](crate::geometry::Matrix3),
/// [`Matrix4`](crate::geometry::Matrix4)); `Matrix` is the value a derivation step and the
/// language hold, of any size, made from such an array with `From`.
///
/// # Examples
/// ```
/// use exactdq::geometry::Matrix;
/// let m = Matrix::from([[1, 2, 3], [4, 5, 6]]);
/// assert_eq!((m.rows(), m.cols()), (2, 3));
/// assert_eq!(m.row(1), &[4, 5, 6]);
/// assert_eq!(m, Matrix::new(2, 3, vec![1, 2, 3, 4, 5, 6])?);
/// assert!(Matrix::new(2, 3, vec![1, 2, 3]).is_err());
/// # Ok::<(), exactdq::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Matrix<T> {
    rows: usize,
    cols: usize,
    entries: Vec<T>,
}

impl<T> Matrix<T> {
    /// The `rows × cols` matrix with `entries` row by row.
    ///
    /// # Errors
    /// [`Error::Degenerate`] when `rows` or `cols` is 0 or `entries` does not have
    /// `rows · cols` entries.
    pub fn new(rows: usize, cols: usize, entries: Vec<T>) -> Result<Self> {
        if rows == 0 || cols == 0 || rows.checked_mul(cols) != Some(entries.len()) {
            return Err(Error::Degenerate {
                what: format!("a {rows}×{cols} matrix with {} entries", entries.len()),
                reason: "is not a matrix: it needs at least one row and one column and \
                         rows × cols entries"
                    .to_owned(),
            });
        }
        Ok(Matrix {
            rows,
            cols,
            entries,
        })
    }

    /// The matrix of a shape known to be right (an operand's, a product's): no check beyond
    /// a debug assertion.
    pub(crate) fn from_shape(rows: usize, cols: usize, entries: Vec<T>) -> Self {
        debug_assert_eq!(rows * cols, entries.len());
        Matrix {
            rows,
            cols,
            entries,
        }
    }

    /// The number of rows.
    #[must_use]
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The number of columns.
    #[must_use]
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// The entries, row by row.
    #[must_use]
    pub fn entries(&self) -> &[T] {
        &self.entries
    }

    /// The entries, row by row, by value.
    #[must_use]
    pub fn into_entries(self) -> Vec<T> {
        self.entries
    }

    /// Row `i` (panics when `i ≥ rows`, as slice indexing does).
    #[must_use]
    pub fn row(&self, i: usize) -> &[T] {
        &self.entries[i * self.cols..(i + 1) * self.cols]
    }

    /// The rows in order.
    pub fn row_slices(&self) -> impl Iterator<Item = &[T]> {
        self.entries.chunks(self.cols.max(1))
    }

    /// The matrix of the same shape with `f` applied to every entry.
    #[must_use]
    pub fn map<'a, U>(&'a self, f: impl FnMut(&'a T) -> U) -> Matrix<U> {
        Matrix {
            rows: self.rows,
            cols: self.cols,
            entries: self.entries.iter().map(f).collect(),
        }
    }
}

impl<T, const C: usize, const R: usize> From<[[T; C]; R]> for Matrix<T> {
    /// The matrix of a row-major array (at least 1×1: `[[T; 0]; R]` and `[[T; C]; 0]` give a
    /// matrix of no entries, which no constructor of exactdq makes).
    fn from(rows: [[T; C]; R]) -> Self {
        Matrix {
            rows: R,
            cols: C,
            entries: rows.into_iter().flatten().collect(),
        }
    }
}
