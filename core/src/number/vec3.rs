//! [`Vec3`], the three-component vector of positions, normals and directions.

use crate::number::scalar::Scalar;
use core::ops::{Add, Mul, Neg, Sub};

/// A 3D vector over a backend's number type: a position, a normal or a direction.
///
/// ```
/// use lightcore::Vec3;
/// let a = Vec3::new(1.0f32, 2.0, 3.0);
/// assert_eq!(a.dot(Vec3::new(1.0, 0.0, -1.0)), -2.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Vec3<S> {
    /// x component.
    pub x: S,
    /// y component.
    pub y: S,
    /// z component.
    pub z: S,
}

impl<S: Scalar> Vec3<S> {
    /// The zero vector.
    pub const ZERO: Self = Vec3 {
        x: S::ZERO,
        y: S::ZERO,
        z: S::ZERO,
    };

    /// `(x, y, z)`.
    ///
    /// ```
    /// let v = lightcore::Vec3::new(1.0f32, 0.0, 0.0);
    /// assert_eq!(v.x, 1.0);
    /// ```
    pub const fn new(x: S, y: S, z: S) -> Self {
        Vec3 { x, y, z }
    }

    /// Converts each component with [`Scalar::from_f32`] (rounded, saturated, NaN as 0).
    ///
    /// ```
    /// use lightcore::{Fx, Vec3};
    /// let v: Vec3<Fx> = Vec3::from_f32([0.5, -1.0, 2.0]);
    /// assert_eq!(v.to_f32(), [0.5, -1.0, 2.0]);
    /// ```
    #[must_use]
    pub fn from_f32(v: [f32; 3]) -> Self {
        Vec3::new(S::from_f32(v[0]), S::from_f32(v[1]), S::from_f32(v[2]))
    }

    /// The components as `f32`.
    ///
    /// ```
    /// assert_eq!(lightcore::Vec3::new(1.0f32, 2.0, 3.0).to_f32(), [1.0, 2.0, 3.0]);
    /// ```
    pub fn to_f32(self) -> [f32; 3] {
        [self.x.to_f32(), self.y.to_f32(), self.z.to_f32()]
    }

    /// The dot product `a . b = ax bx + ay by + az bz`.
    ///
    /// ```
    /// use lightcore::Vec3;
    /// assert_eq!(Vec3::new(1.0f32, 2.0, 3.0).dot(Vec3::new(4.0, 5.0, 6.0)), 32.0);
    /// ```
    #[inline(always)]
    pub fn dot(self, other: Self) -> S {
        self.x * other.x + self.y * other.y + self.z * other.z
    }

    /// [`Vec3::dot`] for unit vectors, the same bits: the products by
    /// [`mul_near_unit`](crate::number::scalar::sealed::Sealed::mul_near_unit), whose path for
    /// operands within 1 is inline in fixed point on a core without a long multiply.
    #[inline(always)]
    pub(crate) fn dot_near_unit(self, other: Self) -> S {
        self.x.mul_near_unit(other.x)
            + self.y.mul_near_unit(other.y)
            + self.z.mul_near_unit(other.z)
    }

    /// The cross product `a × b = (ay bz − az by, az bx − ax bz, ax by − ay bx)`.
    ///
    /// ```
    /// use lightcore::Vec3;
    /// let z = Vec3::new(1.0f32, 0.0, 0.0).cross(Vec3::new(0.0, 1.0, 0.0));
    /// assert_eq!(z, Vec3::new(0.0, 0.0, 1.0));
    /// ```
    #[must_use]
    pub fn cross(self, other: Self) -> Self {
        Vec3::new(
            self.y * other.z - self.z * other.y,
            self.z * other.x - self.x * other.z,
            self.x * other.y - self.y * other.x,
        )
    }

    /// `self * k`, each component scaled.
    ///
    /// ```
    /// use lightcore::Vec3;
    /// assert_eq!(Vec3::new(1.0f32, 2.0, 3.0).scale(2.0), Vec3::new(2.0, 4.0, 6.0));
    /// ```
    #[must_use]
    pub fn scale(self, k: S) -> Self {
        Vec3::new(self.x * k, self.y * k, self.z * k)
    }

    /// `v / |v|` and `1 / |v|`, or `None` when `|v|` is below the backend's
    /// [`Scalar::MIN_DISTANCE`] or not finite. One inverse square root, no division; each
    /// component is rounded once.
    ///
    /// ```
    /// use lightcore::Vec3;
    /// let (dir, inv_len) = Vec3::new(0.0f32, 3.0, 4.0).normalize_with_inv_length().unwrap();
    /// assert!((dir.y - 0.6).abs() < 1e-7 && (inv_len - 0.2).abs() < 1e-7);
    /// assert!(Vec3::<f32>::ZERO.normalize_with_inv_length().is_none());
    /// ```
    pub fn normalize_with_inv_length(self) -> Option<(Self, S::InvLength)> {
        let ([x, y, z], inv) = S::normalized(self.x, self.y, self.z)?;
        Some((Vec3::new(x, y, z), inv))
    }

    /// Each component times `inv` ([`Scalar::mul_inv_length`]): `v / |w|` for `inv = 1/|w|`.
    #[cfg(feature = "area-lights")]
    #[inline(always)]
    pub(crate) fn mul_inv_length(self, inv: S::InvLength) -> Self {
        Vec3::new(
            self.x.mul_inv_length(inv),
            self.y.mul_inv_length(inv),
            self.z.mul_inv_length(inv),
        )
    }

    /// `v / |v|`, or the zero vector when `|v|` is below [`Scalar::MIN_DISTANCE`] or not finite.
    ///
    /// ```
    /// use lightcore::Vec3;
    /// assert_eq!(Vec3::new(0.0f32, 0.0, 2.0).normalize_or_zero(), Vec3::new(0.0, 0.0, 1.0));
    /// assert_eq!(Vec3::<f32>::ZERO.normalize_or_zero(), Vec3::ZERO);
    /// ```
    #[must_use]
    pub fn normalize_or_zero(self) -> Self {
        self.normalize_or_zero_with_inv_length().0
    }

    /// `(v / |v|, 1/|v|, true)`, or zeros and `false` where
    /// [`normalize_with_inv_length`](Self::normalize_with_inv_length) gives `None`; the same
    /// bits where it gives a value. Without a branch in `f32`, so that loops over points
    /// vectorise.
    #[inline(always)]
    pub(crate) fn normalize_or_zero_with_inv_length(self) -> (Self, S::InvLength, bool) {
        let ([x, y, z], inv, ok) = S::normalized_or_zero(self.x, self.y, self.z);
        (Vec3::new(x, y, z), inv, ok)
    }
}

impl<S: Scalar> Add for Vec3<S> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Vec3::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl<S: Scalar> Sub for Vec3<S> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Vec3::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl<S: Scalar> Neg for Vec3<S> {
    type Output = Self;
    fn neg(self) -> Self {
        Vec3::new(-self.x, -self.y, -self.z)
    }
}

impl<S: Scalar> Mul<S> for Vec3<S> {
    type Output = Self;
    fn mul(self, k: S) -> Self {
        self.scale(k)
    }
}

impl<S: Scalar> From<[f32; 3]> for Vec3<S> {
    fn from(v: [f32; 3]) -> Self {
        Vec3::from_f32(v)
    }
}

#[cfg(feature = "glam")]
impl<S: Scalar> From<glam::Vec3> for Vec3<S> {
    /// Converts with [`Scalar::from_f32`].
    fn from(v: glam::Vec3) -> Self {
        Vec3::from_f32(v.to_array())
    }
}

#[cfg(feature = "glam")]
impl<S: Scalar> From<Vec3<S>> for glam::Vec3 {
    fn from(v: Vec3<S>) -> Self {
        glam::Vec3::from_array(v.to_f32())
    }
}

impl Vec3<crate::number::Fx> {
    /// `−v` as a `const fn` (the same saturating bits as `-v`).
    pub(crate) const fn negated(self) -> Self {
        const fn neg(v: crate::number::Fx) -> crate::number::Fx {
            crate::number::Fx::from_bits(v.to_bits().saturating_neg())
        }
        Vec3::new(neg(self.x), neg(self.y), neg(self.z))
    }
}
