//! [`HemisphereAmbient`]: an ambient light with a sky colour above and a ground colour below.

use crate::number::{Rgb, Scalar, Vec3};

crate::light::declare_light! {
    /// Sky and ground colours blended by the normal's elevation:
    /// `La(n) = ground · (1 − k) + sky · k`, `k = clamp(0.5 · (n . up) + 0.5)`.
    ///
    /// An alternative to the constant ambient light `La` of the rendering equation: a surface
    /// facing `up` receives `sky`, one facing down `ground`, one facing sideways their mean. It
    /// costs one dot product and a blend per point, and no light direction. Set it with
    /// [`LightSet::set_hemisphere_ambient`](crate::LightSet::set_hemisphere_ambient).
    ///
    /// Accuracy, for unit normals and colours up to 2 (asserted by host-tests'
    /// `hemisphere_accuracy_as_documented`): `f32`, within 2.4e-7 (a few ulp); `Fx`, within 2^-18.
    ///
    /// ```
    /// use lightcore::{HemisphereAmbient, Rgb, Vec3};
    /// let h = HemisphereAmbient::<f32>::new([0.4, 0.6, 1.0], [0.2, 0.1, 0.0], [0.0, 1.0, 0.0]).unwrap();
    /// assert_eq!(h.at(Vec3::new(0.0, 1.0, 0.0)), Rgb::new(0.4, 0.6, 1.0)); // facing the sky
    /// assert_eq!(h.at(Vec3::new(0.0, -1.0, 0.0)), Rgb::new(0.2, 0.1, 0.0)); // facing the ground
    /// assert_eq!(h.at(Vec3::new(1.0, 0.0, 0.0)).r, 0.3); // sideways: the mean
    /// ```
    HemisphereAmbient<S> {
        sky: Rgb = color(sky, SkyColor),
        ground: Rgb = color(ground, GroundColor),
        up: Vec3 = direction(up, Up),
    }
    new {
        /// Sky colour `sky`, ground colour `ground`, and `up`, the direction toward the sky (any
        /// length; normalised here).
        ///
        /// Refused: a colour not finite, negative or above [`Scalar::MAX_VALUE`] (`SkyColor`,
        /// `GroundColor`); `up` not finite or of zero length (`Up`).
        ///
        /// ```
        /// use lightcore::{HemisphereAmbient, Parameter, Reason};
        /// let e = HemisphereAmbient::<f32>::new([1.0; 3], [0.5; 3], [0.0; 3]).unwrap_err();
        /// assert_eq!((e.parameter, e.reason), (Parameter::Up, Reason::ZeroLength));
        /// ```
    }
    new_const {
        /// ```
        /// use lightcore::{unwrap_const, Fx, HemisphereAmbient};
        /// const SKY: HemisphereAmbient<Fx> = unwrap_const!(HemisphereAmbient::new_const([0.4, 0.6, 1.0], [0.2; 3], [0.0, 2.0, 0.0]));
        /// assert_eq!(SKY, HemisphereAmbient::new([0.4, 0.6, 1.0], [0.2; 3], [0.0, 2.0, 0.0]).unwrap());
        /// ```
    }
}

impl<S: Scalar> HemisphereAmbient<S> {
    /// The sky colour.
    ///
    /// ```
    /// use lightcore::HemisphereAmbient;
    /// let h = HemisphereAmbient::<f32>::new([1.0; 3], [0.5; 3], [0.0, 0.0, 2.0]).unwrap();
    /// assert_eq!(h.sky().g, 1.0);
    /// ```
    pub fn sky(&self) -> Rgb<S> {
        self.sky
    }

    /// The ground colour.
    ///
    /// ```
    /// use lightcore::HemisphereAmbient;
    /// let h = HemisphereAmbient::<f32>::new([1.0; 3], [0.5; 3], [0.0, 0.0, 2.0]).unwrap();
    /// assert_eq!(h.ground().g, 0.5);
    /// ```
    pub fn ground(&self) -> Rgb<S> {
        self.ground
    }

    /// `up`, normalised.
    ///
    /// ```
    /// use lightcore::{HemisphereAmbient, Vec3};
    /// let h = HemisphereAmbient::<f32>::new([1.0; 3], [0.5; 3], [0.0, 0.0, 2.0]).unwrap();
    /// assert_eq!(h.up(), Vec3::new(0.0, 0.0, 1.0));
    /// ```
    pub fn up(&self) -> Vec3<S> {
        self.up
    }

    /// `La(n) = ground · (1 − k) + sky · k` with `k = clamp(0.5 · (n . up) + 0.5)`. Any `n` is
    /// accepted (the clamp keeps the blend between the two colours).
    ///
    /// ```
    /// use lightcore::{Fx, HemisphereAmbient, Scalar, Vec3};
    /// let h = HemisphereAmbient::<Fx>::new([1.0; 3], [0.0; 3], [0.0, 1.0, 0.0]).unwrap();
    /// let la = h.at(Vec3::from_f32([0.0, 0.6, 0.8])).g.to_f32();
    /// assert!((la - 0.8).abs() < 1e-6); // 0.5 · 0.6 + 0.5
    /// ```
    pub fn at(&self, n: Vec3<S>) -> Rgb<S> {
        let k = Self::sky_share(n, self.up);
        self.ground.scale(S::ONE - k) + self.sky.scale(k)
    }

    /// `k = clamp(0.5 · (n . up) + 0.5)`, the sky's share of the blend at `n`.
    pub(crate) fn sky_share(n: Vec3<S>, up: Vec3<S>) -> S {
        (S::HALF * n.dot(up) + S::HALF).clamp01()
    }
}
