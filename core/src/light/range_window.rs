//! [`RangeWindow`]: a point or spot light's optional range `r`, beyond which it gives nothing.

use crate::error::{Error, Parameter};
use crate::number::Fx;
use crate::number::input::NumberInput;
use crate::number::input::positive_length;
use crate::number::input::{attempt, fx_positive_length};
use crate::number::{Scalar, Vec3};

/// A smooth range window: `w = (clamp(1 − (|p − x| / r)^4))^2` ([`RangeWindow::new`], the
/// window of Filament, three.js and Unreal), or glTF's `w = clamp(1 − (|p − x| / r)^4)`
/// ([`RangeWindow::gltf`], the one `KHR_lights_punctual` recommends beside its inverse-square
/// decay: not squared, so it falls later and ends with a steeper slope).
///
/// `w` is 1 at the light, falls smoothly, and is exactly 0 from `|p − x| = r` on, with a
/// zero slope there, so a light with a range ends without a visible edge and a light set can
/// skip it for points it cannot reach ([`RangeWindow::reaches`], a box test before any
/// square root). The window multiplies the light's other factors (decay, cone); a light
/// without a range is not windowed, and its results are bit for bit those of a light built
/// without one.
///
/// Accuracy (against f64 over 200,000 ranges from 0.05 to 500 and distances up to 1.2 r,
/// asserted by host-tests' `range_window_accuracy_as_documented`): `f32`, within 4.4e-7;
/// `Fx`, within `1.3e-6 / r + 4e-6` absolute: the distance carries Q12.20's rounding
/// (2^-21), which the window's slope (at most 2.6) scales by `1/r`, so small ranges are the
/// weakest (up to 3e-5 at `r = 0.05`); `1/r` itself is held with 30 significant bits, as an
/// inverse length, so large ranges lose nothing.
///
/// ```
/// use lightcore::RangeWindow;
/// let w = RangeWindow::<f32>::new(2.0).unwrap();
/// assert_eq!(w.factor(0.0), 1.0);
/// assert_eq!(w.factor(1.0), (1.0f32 - 1.0 / 16.0).powi(2)); // (1 − (1/2)^4)^2
/// assert_eq!(w.factor(2.0), 0.0);
/// assert_eq!(w.factor(5.0), 0.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct RangeWindow<S: Scalar> {
    range: S,
    inv_range: S::InvLength,
    /// Whether the window is squared (Filament's) or not (glTF's).
    squared: bool,
}

impl<S: Scalar> RangeWindow<S> {
    /// The window of range `r`.
    ///
    /// Refused: `r` not finite, `NotFinite`; `r <= 0`, `NotPositive`; above
    /// [`Scalar::MAX_VALUE`] or below the backend's smallest distance
    /// ([`Scalar::MIN_DISTANCE`]: 2^-20 in f32, 2^-11 in fixed point), `OutOfRange`.
    ///
    /// ```
    /// use lightcore::{Parameter, RangeWindow, Reason};
    /// let e = RangeWindow::<f32>::new(0.0).unwrap_err();
    /// assert_eq!((e.parameter, e.reason), (Parameter::Range, Reason::NotPositive));
    /// ```
    pub fn new(r: impl NumberInput<S>) -> Result<Self, Error> {
        // 1/r as an inverse length: full precision in fixed point at any range.
        let (range, inv_range) = positive_length(r, Parameter::Range)?;
        Ok(RangeWindow {
            range,
            inv_range,
            squared: true,
        })
    }

    /// glTF's window of range `r`, `w = clamp(1 − (|p − x| / r)^4)` (not squared). Refused as
    /// [`RangeWindow::new`].
    ///
    /// ```
    /// use lightcore::RangeWindow;
    /// let w = RangeWindow::<f32>::gltf(2.0).unwrap();
    /// assert_eq!(w.factor(1.0), 1.0 - 1.0 / 16.0);
    /// assert!(!w.is_squared() && RangeWindow::<f32>::new(2.0).unwrap().is_squared());
    /// ```
    pub fn gltf(r: impl NumberInput<S>) -> Result<Self, Error> {
        Ok(RangeWindow {
            squared: false,
            ..Self::new(r)?
        })
    }

    /// Whether the window is squared ([`RangeWindow::new`]) rather than glTF's
    /// ([`RangeWindow::gltf`]).
    #[must_use]
    pub fn is_squared(&self) -> bool {
        self.squared
    }

    /// `r`.
    ///
    /// ```
    /// assert_eq!(lightcore::RangeWindow::<f32>::new(3.0).unwrap().range(), 3.0);
    /// ```
    pub fn range(&self) -> S {
        self.range
    }

    /// `w = (clamp(1 − (distance / r)^4))^2` for `distance = |p − x|`, or for glTF's window
    /// `clamp(1 − (distance / r)^4)`.
    ///
    /// ```
    /// use lightcore::{Fx, RangeWindow, Scalar};
    /// let w = RangeWindow::<Fx>::new(4.0).unwrap();
    /// assert_eq!(w.factor(Fx::from_f32(4.0)), Fx::ZERO);
    /// assert!((w.factor(Fx::from_f32(2.0)).to_f32() - 0.878_906_25).abs() < 1e-5); // (15/16)^2
    /// ```
    pub fn factor(&self, distance: S) -> S {
        let t = distance.mul_inv_length(self.inv_range);
        let t2 = t * t;
        let w = (S::ONE - t2 * t2).clamp01();
        // A select, not a branch, so that the batch loop stays free of branches.
        let squared = w * w;
        if self.squared { squared } else { w }
    }

    /// Whether a point at `offset = p − x` from the light can be reached: false when any
    /// component is at least `r` (then `|p − x| >= r` and the window is 0). A box test, so a
    /// point it lets through may still be out of range; the window then gives 0.
    ///
    /// ```
    /// use lightcore::{RangeWindow, Vec3};
    /// let w = RangeWindow::<f32>::new(2.0).unwrap();
    /// assert!(w.reaches(Vec3::new(1.9, 1.9, 0.0)));
    /// assert!(!w.reaches(Vec3::new(0.0, -2.0, 0.0)));
    /// ```
    pub fn reaches(&self, offset: Vec3<S>) -> bool {
        let within = |v: S| v < self.range && v > -self.range;
        within(offset.x) && within(offset.y) && within(offset.z)
    }
}

impl RangeWindow<Fx> {
    /// [`RangeWindow::gltf`] as a `const fn`, in fixed point (compile time in a `const` or
    /// `static`; the same checks and bits).
    pub const fn gltf_const(r: f32) -> Result<Self, Error> {
        match Self::new_const(r) {
            Ok(w) => Ok(RangeWindow {
                squared: false,
                ..w
            }),
            Err(e) => Err(e),
        }
    }

    /// [`RangeWindow::new`] as a `const fn`, in fixed point, from `f32` values: in a `const` or
    /// `static` it runs at compile time, so no float is linked for it, and
    /// [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The
    /// same checks and the same bits as [`RangeWindow::new`].
    pub const fn new_const(r: f32) -> Result<Self, Error> {
        let (range, inv_range) = attempt!(fx_positive_length(r, Parameter::Range));
        Ok(RangeWindow {
            range,
            inv_range,
            squared: true,
        })
    }
}

/// Where a positional light reaches: everywhere ([`Everywhere`]) or within a [`RangeWindow`].
/// A type rather than an `Option`, so that the batch loop of a light without a range has no
/// window code in it at all.
pub(crate) trait Reach<S: Scalar>: Copy {
    /// Whether a point at `offset = p − x` can be reached (a box test).
    fn reaches(&self, offset: Vec3<S>) -> bool;
    /// `factor · w`, `w` the window at distance `offset · lx = |p − x|`.
    fn apply(&self, factor: S, offset: Vec3<S>, direction: Vec3<S>) -> S;
}

/// A light without a range: it reaches every point, and its factor is unchanged.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Everywhere;

impl<S: Scalar> Reach<S> for Everywhere {
    #[inline(always)]
    fn reaches(&self, _offset: Vec3<S>) -> bool {
        true
    }
    #[inline(always)]
    fn apply(&self, factor: S, _offset: Vec3<S>, _direction: Vec3<S>) -> S {
        factor
    }
}

impl<S: Scalar> Reach<S> for RangeWindow<S> {
    #[inline(always)]
    fn reaches(&self, offset: Vec3<S>) -> bool {
        RangeWindow::reaches(self, offset)
    }
    #[inline(always)]
    fn apply(&self, factor: S, offset: Vec3<S>, direction: Vec3<S>) -> S {
        factor * self.factor(offset.dot(direction))
    }
}

/// The direction and inverse distance of `offset = p − x`, and whether the point is lit: not
/// when it is too close to the light or out of its reach (the direction and inverse distance
/// are then zero, or left as they are).
#[inline(always)]
pub(crate) fn cull<S: Scalar>(
    reach: &impl Reach<S>,
    offset: Vec3<S>,
) -> (Vec3<S>, S::InvLength, bool) {
    let reached = reach.reaches(offset);
    let (direction, inv_distance, near) = offset.normalize_or_zero_with_inv_length();
    (direction, inv_distance, reached && near)
}
