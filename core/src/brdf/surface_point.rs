//! [`SurfacePoint`]: the point a BRDF is evaluated at.

use crate::number::{Scalar, Vec3};

/// The point being shaded: position `x`, unit normal `n`, unit direction toward the viewer `wr`.
///
/// ```
/// use lightcore::{SurfacePoint, Vec3};
/// let p = SurfacePoint::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, 0.0, 1.0));
/// assert_eq!(p.normal.y, 1.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SurfacePoint<S> {
    /// `x`.
    pub position: Vec3<S>,
    /// `n`, the unit surface normal.
    pub normal: Vec3<S>,
    /// `wr`, the unit direction from `x` toward the viewer.
    pub view: Vec3<S>,
}

impl<S: Scalar> SurfacePoint<S> {
    /// The point `x` with normal `n`, seen from the direction `wr`.
    ///
    /// The vectors are taken as given: normalise them first. Shading accepts any value (see
    /// [`shade_with`](crate::shade_with)).
    ///
    /// ```
    /// use lightcore::{SurfacePoint, Vec3};
    /// let p = SurfacePoint::new(Vec3::<f32>::ZERO, Vec3::new(0.0, 0.0, 1.0), Vec3::new(0.0, 0.0, 1.0));
    /// assert_eq!(p.view.z, 1.0);
    /// ```
    pub const fn new(position: Vec3<S>, normal: Vec3<S>, view: Vec3<S>) -> Self {
        SurfacePoint {
            position,
            normal,
            view,
        }
    }

    /// The point from `f32` components, converted with [`Scalar::from_f32`].
    ///
    /// ```
    /// use lightcore::{Fx, SurfacePoint};
    /// let p = SurfacePoint::<Fx>::from_f32([0.0; 3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]);
    /// assert_eq!(p.normal.to_f32(), [0.0, 1.0, 0.0]);
    /// ```
    #[must_use]
    pub fn from_f32(position: [f32; 3], normal: [f32; 3], view: [f32; 3]) -> Self {
        SurfacePoint::new(
            Vec3::from_f32(position),
            Vec3::from_f32(normal),
            Vec3::from_f32(view),
        )
    }
}

impl SurfacePoint<crate::number::Fx> {
    /// [`SurfacePoint::from_f32`] as a `const fn`, in fixed point: surface points in a `const`
    /// or `static` (an LED strip's LEDs, say) made at compile time, so no float is linked for
    /// them. The same bits.
    ///
    /// ```
    /// use lightcore::{Fx, SurfacePoint};
    /// const LEDS: [SurfacePoint<Fx>; 2] = [
    ///     SurfacePoint::new_const([0.0; 3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]),
    ///     SurfacePoint::new_const([0.1, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]),
    /// ];
    /// assert_eq!(LEDS[1], SurfacePoint::from_f32([0.1, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]));
    /// ```
    #[must_use]
    pub const fn new_const(position: [f32; 3], normal: [f32; 3], view: [f32; 3]) -> Self {
        const fn v(c: [f32; 3]) -> Vec3<crate::number::Fx> {
            use crate::number::Fx;
            Vec3::new(Fx::from_f32(c[0]), Fx::from_f32(c[1]), Fx::from_f32(c[2]))
        }
        SurfacePoint::new(v(position), v(normal), v(view))
    }
}
