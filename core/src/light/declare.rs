//! The two macros a light model is declared with: [`declare_light!`] writes its struct and
//! constructors from one list of its fields, [`light_fields!`] its accessors and setters.

use crate::error::{Error, Parameter};
use crate::number::input::{attempt, direction, fx_direction};
use crate::number::{Fx, Scalar, Vec3, VectorInput};

/// Declares a light: the struct, `new` and `new_const` (and for an aimed light `aimed_at` and
/// `aimed_at_const`) from one list of its fields, in the order the constructors take them and
/// check them (so the first refused parameter is the one reported):
///
/// ```text
/// declare_light! {
///     /// The struct's doc.
///     SpotLight<S: Scalar> {          // or `<S>`: the struct's bound
///         position: Vec3 = point(position, Position),
///         axis: Vec3 = axis(aim),
///         color: Rgb = color(color_l, LightColor),
///         cone: Cone = given(cone),
///     }
///     window: window,                 // optional: a range window, `None` when built
///     new { /// The doc of `new`. }
///     aimed_at { /// The doc. }       // only for a light that starts as above
///     new_const { /// Its example. }
///     fields "an f32 example": position axis color cone;  // optional: `light_fields!`
///     illuminate { /// The formula. } // optional: `LightModel` from the light's `toward`
/// }
/// ```
///
/// Each field is stored as its type of `S` and built from the argument named in brackets by
/// its check: `point` (finite, within `MAX_VALUE`), `direction` (normalised), `axis` (minus the
/// normalised aim: the spot's `d`), `color` (finite, non-negative, within `MAX_VALUE`), each
/// refusing with the parameter named, or `given` (an already checked value, such as a
/// [`Cone`](crate::Cone)). `new` takes the arguments as `VectorInput`, `ColorInput` or the
/// given type; `new_const` as `[f32; 3]` or the given type in fixed point, and runs the same
/// checks at compile time.
macro_rules! declare_light {
    // An aimed light: it starts with its position and its axis, so it can also be built
    // from a target; `aimed_at` passes the aim from `position` to `target` to `new`.
    (
        $(#[$doc:meta])*
        $model:ident<S $(: $bound:ident)?> {
            position: Vec3 = point(position, Position),
            axis: Vec3 = axis(aim),
            $($field:ident: $ty:ident = $check:ident($arg:ident $(, $param:ident)?),)*
        }
        $(window: $window:ident,)?
        new { $(#[$new_doc:meta])* }
        aimed_at { $(#[$aimed_doc:meta])* }
        $($rest:tt)*
    ) => {
        crate::light::declare_light! {
            $(#[$doc])*
            $model<S $(: $bound)?> {
                position: Vec3 = point(position, Position),
                axis: Vec3 = axis(aim),
                $($field: $ty = $check($arg $(, $param)?),)*
            }
            $(window: $window,)?
            new { $(#[$new_doc])* }
            $($rest)*
        }

        impl<S: crate::number::Scalar> $model<S> {
            $(#[$aimed_doc])*
            pub fn aimed_at<V: crate::number::VectorInput<S>>(
                position: V,
                target: V,
                $($arg: crate::light::declare_light!(@input $check $ty),)*
            ) -> Result<Self, crate::error::Error> {
                Self::new(position, crate::number::VectorInput::aim_at(position, target)?, $($arg),*)
            }
        }

        impl $model<crate::number::Fx> {
            #[doc = concat!("[`", stringify!($model), "::aimed_at`] as a `const fn`, in fixed point, from `f32` values (compile time in a `const` or `static`; the same checks and bits).")]
            pub const fn aimed_at_const(
                position: [f32; 3],
                target: [f32; 3],
                $($arg: crate::light::declare_light!(@const_input $check $ty),)*
            ) -> Result<Self, crate::error::Error> {
                let aim = crate::number::input::attempt!(crate::number::input::aim_between(position, target));
                Self::new_const(position, aim, $($arg),*)
            }
        }
    };
    (
        $(#[$doc:meta])*
        $model:ident<S $(: $bound:ident)?> {
            $($field:ident: $ty:ident = $check:ident($arg:ident $(, $param:ident)?),)*
        }
        $(window: $window:ident,)?
        new { $(#[$new_doc:meta])* }
        new_const { $(#[$const_doc:meta])* }
        $(fields $example:literal: $($accessor:ident)*;)?
        $(illuminate { $(#[$illuminate_doc:meta])* })?
    ) => {
        $(crate::light::light_fields!($model, $example, $($accessor)*);)?

        $(impl<S: crate::number::Scalar> crate::light::LightModel<S> for $model<S> {
            $(#[$illuminate_doc])*
            fn illuminate(&self, x: crate::number::Vec3<S>) -> crate::light::Illumination<S> {
                crate::light::Illumination::from_factor(self.color, self.toward(x))
            }
        })?

        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq)]
        #[cfg_attr(feature = "defmt", derive(defmt::Format))]
        pub struct $model<S $(: $bound)?> {
            $($field: $ty<S>,)*
            $($window: Option<crate::light::RangeWindow<S>>,)?
        }

        impl<S: crate::number::Scalar> $model<S> {
            $(#[$new_doc])*
            pub fn new(
                $($arg: crate::light::declare_light!(@input $check $ty),)*
            ) -> Result<Self, crate::error::Error> {
                Ok($model {
                    $($field: crate::light::declare_light!(@checked $check $arg $(, $param)?),)*
                    $($window: None,)?
                })
            }
        }

        impl $model<crate::number::Fx> {
            #[doc = concat!("[`", stringify!($model), "::new`] as a `const fn`, in fixed point, from `f32` values: in a `const` or `static` it runs at compile time, so no float is linked for it, and [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The same checks and the same bits as [`", stringify!($model), "::new`].")]
            ///
            $(#[$const_doc])*
            pub const fn new_const(
                $($arg: crate::light::declare_light!(@const_input $check $ty),)*
            ) -> Result<Self, crate::error::Error> {
                Ok($model {
                    $($field: crate::light::declare_light!(@const_checked $check $arg $(, $param)?),)*
                    $($window: None,)?
                })
            }
        }
    };
    // What `new` takes for each check, and what `new_const` takes.
    (@input color $ty:ident) => { impl crate::number::ColorInput<S> };
    (@input given $ty:ident) => { $ty<S> };
    (@input $check:ident $ty:ident) => { impl crate::number::VectorInput<S> };
    (@const_input given $ty:ident) => { $ty<crate::number::Fx> };
    (@const_input $check:ident $ty:ident) => { [f32; 3] };
    // The checks, at run time and at compile time.
    (@checked given $arg:ident) => { $arg };
    (@checked axis $arg:ident) => { crate::light::declare::axis($arg)? };
    (@checked $check:ident $arg:ident, $param:ident) => {
        crate::number::input::$check($arg, crate::error::Parameter::$param)?
    };
    (@const_checked given $arg:ident) => { $arg };
    (@const_checked axis $arg:ident) => {
        crate::number::input::attempt!(crate::light::declare::fx_axis($arg))
    };
    (@const_checked point $arg:ident, $param:ident) => {
        crate::number::input::attempt!(crate::number::input::fx_point($arg, crate::error::Parameter::$param))
    };
    (@const_checked direction $arg:ident, $param:ident) => {
        crate::number::input::attempt!(crate::number::input::fx_direction($arg, crate::error::Parameter::$param))
    };
    (@const_checked color $arg:ident, $param:ident) => {
        crate::number::input::attempt!(crate::number::input::fx_color($arg, crate::error::Parameter::$param))
    };
}
pub(crate) use declare_light;

/// The axis `d = −aim/|aim|` of a light shining in the direction `aim`, pointing from the lit
/// area back toward the light as the lecture's `cos a = lx . d` needs (`new`, `set_aim`).
pub(crate) fn axis<S: Scalar>(aim: impl VectorInput<S>) -> Result<Vec3<S>, Error> {
    let aim: Vec3<S> = direction(aim, Parameter::Aim)?;
    Ok(-aim)
}

/// [`axis`] at compile time, in fixed point, from `f32` values (`new_const`).
pub(crate) const fn fx_axis(aim: [f32; 3]) -> Result<Vec3<Fx>, Error> {
    Ok(attempt!(fx_direction(aim, Parameter::Aim)).negated())
}

/// The accessors and setters the light models share, declared once: `light_fields!(Model,
/// "an f32 example", field ...)` writes them for `Model`, each with its doc and an example on
/// the example light, which has `p` (or `c`) at (0, 2, 0), an aim straight down, `l = 0.5`, a
/// cone (0.9, 0.8), `beta = 1`, `g = 2` and `R = 0.5`. The setters check as the constructors do
/// and leave the light unchanged when they refuse.
macro_rules! light_fields {
    ($model:ident, $example:literal, $($field:ident)*) => {
        $(crate::light::light_fields!(@$field $model $example);)*
    };
    // A getter: its doc and what its example asserts.
    (@get $model:ident $example:literal $name:ident: $ty:ty, $doc:literal, $check:expr) => {
        impl<S: crate::number::Scalar> $model<S> {
            #[doc = $doc]
            ///
            /// ```
            #[doc = concat!("let l: lightcore::", stringify!($model), "<f32> = ", $example, ";")]
            #[doc = concat!("assert_eq!(", $check, ");")]
            /// ```
            #[must_use]
            pub fn $name(&self) -> $ty {
                self.$name
            }
        }
    };
    // A setter: `$field` from the checked `$arg`, its example's call and the parameter a
    // refused value names.
    (@set $model:ident $example:literal $setter:ident($arg:ident: $input:ident) $field:ident = $value:expr, $param:ident,
        $doc:literal, $call:literal, $check:expr, $refused:literal) => {
        impl<S: crate::number::Scalar> $model<S> {
            #[doc = concat!($doc, " (refused as in [`", stringify!($model), "::new`]).")]
            ///
            /// ```
            #[doc = concat!("let mut l: lightcore::", stringify!($model), "<f32> = ", $example, ";")]
            #[doc = concat!("l.", stringify!($setter), "(", $call, ").unwrap();")]
            #[doc = concat!("assert_eq!(", $check, ");")]
            #[doc = concat!("assert_eq!(l.", stringify!($setter), "(", $refused, ").unwrap_err().parameter, lightcore::Parameter::", stringify!($param), ");")]
            /// ```
            pub fn $setter(
                &mut self,
                $arg: impl crate::number::$input<S>,
            ) -> Result<(), crate::error::Error> {
                self.$field = $value;
                Ok(())
            }
        }
    };
    (@position $model:ident $example:literal) => {
        crate::light::light_fields!(@point $model $example position set_position,
            "`p`, the light's position.", "Moves the light to `position`");
    };
    (@center $model:ident $example:literal) => {
        crate::light::light_fields!(@point $model $example center set_center,
            "`c`, the centre.", "Moves the light's centre to `center`");
    };
    // A point of the light (its position or centre), at (0, 2, 0) in the example.
    (@point $model:ident $example:literal $field:ident $setter:ident, $doc:literal, $moves:literal) => {
        crate::light::light_fields!(@get_set $model $example $field: Vec3, $doc, "(0.0, 2.0, 0.0)",
            $setter($field: VectorInput) = crate::number::input::point($field, crate::error::Parameter::Position)?,
            Position, $moves, "[1.0, 4.0, 0.0]", "(1.0, 4.0, 0.0)", "[f32::NAN; 3]");
    };
    (@axis $model:ident $example:literal) => {
        crate::light::light_fields!(@get_set $model $example axis: Vec3,
            "`d`, the unit axis pointing from the lit area back toward the light (minus the aim).", "(0.0, 1.0, 0.0)",
            set_aim(aim: VectorInput) = crate::light::declare::axis(aim)?,
            Aim, "Aims the light in the direction `aim`, of any length", "[2.0, 0.0, 0.0]", "(-1.0, 0.0, 0.0)", "[0.0; 3]");
    };
    (@direction $model:ident $example:literal) => {
        crate::light::light_fields!(@get_set $model $example direction: Vec3, "`d`, the unit direction toward the light.", "(0.0, 1.0, 0.0)",
            set_direction(toward_light: VectorInput) = crate::number::input::direction(toward_light, crate::error::Parameter::Direction)?,
            Direction, "Turns the light to come from `toward_light`, of any length", "[3.0, 0.0, 0.0]", "(1.0, 0.0, 0.0)", "[0.0; 3]");
    };
    (@color $model:ident $example:literal) => {
        crate::light::light_fields!(@get_set $model $example color: Rgb, "`l`, the light's colour.", "(0.5, 0.5, 0.5)",
            set_color(color_l: ColorInput) = crate::number::input::color(color_l, crate::error::Parameter::LightColor)?,
            LightColor, "Recolours the light", "[0.0, 1.0, 0.0]", "(0.0, 1.0, 0.0)", "[-1.0; 3]");
    };
    // A getter and its setter: the field's value in the example light (`$now`, the arguments
    // of `Vec3::new` or `Rgb::new`) and after the example's call to the setter (`$after`).
    (@get_set $model:ident $example:literal $field:ident: $ty:ident, $doc:literal, $now:literal,
        $setter:ident($arg:ident: $input:ident) = $value:expr,
        $param:ident, $set_doc:literal, $call:literal, $after:literal, $refused:literal) => {
        crate::light::light_fields!(@get $model $example $field: crate::number::$ty<S>, $doc,
            concat!("l.", stringify!($field), "(), lightcore::", stringify!($ty), "::new", $now));
        crate::light::light_fields!(@set $model $example $setter($arg: $input) $field = $value, $param,
            $set_doc, $call, concat!("l.", stringify!($field), "(), lightcore::", stringify!($ty), "::new", $after), $refused);
    };
    // A point or spot light's range window, and what `Positional` reads of the light (its
    // `shaped` is the model's own `shaped_by`).
    (@range $model:ident $example:literal) => {
        impl<S: crate::number::Scalar> $model<S> {
        /// The same light with range `r`: its intensity is multiplied by the [`RangeWindow`](crate::RangeWindow)
        /// `(clamp(1 − (|p − x|/r)^4))^2`, so it gives nothing from `|p − x| = r` on.
        ///
        /// Refused as [`RangeWindow::new`](crate::RangeWindow::new).
        ///
        /// ```
        /// use lightcore::{LightModel, Vec3};
        #[doc = concat!("let l: lightcore::", stringify!($model), "<f32> = ", $example, ";")]
        /// let ranged = l.with_range(1.0).unwrap();
        /// assert_eq!(ranged.illuminate(Vec3::new(0.0, 0.5, 0.0)).intensity.r, 0.0); // 1.5 away
        /// // Half the range away: l (g/d)^beta = 0.5 · 4, times (1 − 1/16)².
        /// let near = ranged.illuminate(Vec3::new(0.0, 1.5, 0.0)).intensity.r;
        /// assert!((near - 2.0 * (15.0f32 / 16.0).powi(2)).abs() < 1e-6);
        /// ```
        pub fn with_range(
            self,
            r: impl crate::number::NumberInput<S>,
        ) -> Result<Self, crate::error::Error> {
            Ok($model {
                window: Some(crate::light::RangeWindow::new(r)?),
                ..self
            })
        }

        /// The same light with the window `window` (for glTF's, [`RangeWindow::gltf`](crate::RangeWindow::gltf)).
        ///
        /// ```
        #[doc = concat!("let l: lightcore::", stringify!($model), "<f32> = ", $example, ";")]
        /// let gltf = l.with_window(lightcore::RangeWindow::gltf(10.0).unwrap());
        /// assert!(!gltf.range_window().unwrap().is_squared());
        /// ```
        #[must_use]
        pub fn with_window(self, window: crate::light::RangeWindow<S>) -> Self {
            $model {
                window: Some(window),
                ..self
            }
        }

        /// The range window, if the light has one.
        ///
        /// ```
        #[doc = concat!("let l: lightcore::", stringify!($model), "<f32> = ", $example, ";")]
        /// assert!(l.range_window().is_none());
        /// assert_eq!(l.with_range(5.0).unwrap().range_window().unwrap().range(), 5.0);
        /// ```
        #[must_use]
        pub fn range_window(&self) -> Option<crate::light::RangeWindow<S>> {
            self.window
        }
    }

    impl $model<crate::number::Fx> {
        #[doc = concat!("[`", stringify!($model), "::with_range`] as a `const fn`, in fixed point, from `f32` values: in a `const` or `static` it runs at compile time, so no float is linked for it, and [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The same checks and the same bits as [`", stringify!($model), "::with_range`].")]
        pub const fn with_range_const(self, r: f32) -> Result<Self, crate::error::Error> {
            Ok($model {
                window: Some(crate::number::input::attempt!(crate::light::RangeWindow::new_const(r))),
                ..self
            })
        }
    }

    impl<S: crate::number::Scalar> crate::light::point::Positional<S> for $model<S> {
        #[inline(always)]
        fn position(&self) -> crate::number::Vec3<S> {
            self.position
        }
        #[inline(always)]
        fn decay(&self) -> crate::light::Decay<S> {
            self.decay
        }
        #[inline(always)]
        fn window(&self) -> Option<&crate::light::RangeWindow<S>> {
            self.window.as_ref()
        }
        #[inline(always)]
        fn shaped(&self, k: S, direction: crate::number::Vec3<S>) -> S {
            self.shaped_by(k, direction)
        }
    }
    };
    (@cone $model:ident $example:literal) => {
        crate::light::light_fields!(@get $model $example cone: crate::light::Cone<S>,
            "The cone.", "(l.cone().inner_cosine(), l.cone().outer_cosine()), (0.9, 0.8)");
    };
    (@decay $model:ident $example:literal) => {
        crate::light::light_fields!(@get $model $example decay: crate::light::Decay<S>,
            "The decay.", "l.decay().beta(), 1");
    };
    (@radius $model:ident $example:literal) => {
        crate::light::light_fields!(@get $model $example radius: S, "`R`, the radius.", "l.radius(), 0.5");
    };
    (@target_distance $model:ident $example:literal) => {
        crate::light::light_fields!(@get $model $example target_distance: S,
            "`g`, the target distance.", "l.target_distance(), 2.0");
    };
}
pub(crate) use light_fields;
