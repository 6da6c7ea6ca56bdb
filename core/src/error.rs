//! [`Error`]: why a light, material or light set was refused.

use core::fmt;

/// A parameter of a light, material or light set that a constructor refused, and why.
///
/// Displays as `parameter: reason`, in CONVENTIONS.md's names:
///
/// ```
/// use lightcore::{Cone, Error, Parameter, Reason};
/// let err: Error = Cone::<f32>::new(0.5, 0.9).unwrap_err();
/// assert_eq!(err, Error { parameter: Parameter::InnerCosine, reason: Reason::NotAboveOuterCosine });
/// assert_eq!(
///     format!("{err}"),
///     "c_in (cosine of the inner half-angle): must be greater than c_out"
/// );
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
// Aligned as a word, so that a constructor's `Result<T, Error>` keeps its error at an aligned
// offset: moving one is then word copies, where with two bytes' alignment the Cortex-M0 calls
// `memcpy` for the unaligned rest (the size probe: 580 bytes of flash less).
#[repr(align(4))]
pub struct Error {
    /// The parameter that was refused.
    pub parameter: Parameter,
    /// Why it was refused.
    pub reason: Reason,
}

/// The parameter named by an [`Error`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum Parameter {
    /// `d` of a directional light: the direction toward the light.
    Direction,
    /// `p`, the position of a positional light.
    Position,
    /// The point a spot light is aimed at.
    Target,
    /// The direction a spot light emits in (its aim).
    Aim,
    /// `l`, the light colour.
    LightColor,
    /// `g`, the target distance of the decay.
    TargetDistance,
    /// `beta`, the decay exponent.
    Beta,
    /// `c_in`, the cosine of the inner half-angle.
    InnerCosine,
    /// `c_out`, the cosine of the outer half-angle.
    OuterCosine,
    /// The inner half-angle of a cone given as an angle.
    InnerAngle,
    /// The outer half-angle of a cone given as an angle.
    OuterAngle,
    /// `md`, the diffuse colour.
    DiffuseColor,
    /// `ms`, the specular colour.
    SpecularColor,
    /// `gamma`, the specular exponent.
    Exponent,
    /// `Le`, the emitted colour.
    Emission,
    /// `ma`, the ambient material colour.
    AmbientColor,
    /// `La`, the ambient light colour.
    AmbientLight,
    /// `r`, the range of a point or spot light's window.
    Range,
    /// `up`, the direction of the sky in a hemisphere ambient light.
    Up,
    /// The sky colour of a hemisphere ambient light.
    SkyColor,
    /// The ground colour of a hemisphere ambient light.
    GroundColor,
    /// `R`, the radius of a sphere or disk light.
    Radius,
    /// The direction a disk or quad light faces (emits toward).
    Facing,
    /// The first edge of a quad light.
    EdgeU,
    /// The second edge of a quad light.
    EdgeV,
    /// The light set itself.
    LightSet,
}

/// Why a parameter was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum Reason {
    /// A component is NaN or infinite.
    NotFinite,
    /// A colour component is negative.
    Negative,
    /// A direction has (nearly) zero length: below the backend's smallest distance.
    ZeroLength,
    /// The value does not fit the backend's domain (see [`Scalar::MAX_VALUE`](crate::Scalar::MAX_VALUE)).
    OutOfRange,
    /// The value must be greater than zero.
    NotPositive,
    /// `beta` must be 0, 1 or 2.
    NotADecayExponent,
    /// `c_in` must be greater than `c_out`.
    NotAboveOuterCosine,
    /// A cosine must lie in [-1, 1].
    NotACosine,
    /// A cone's half-angle must lie between 0 and half a turn (π radians, 180 degrees).
    NotAHalfAngle,
    /// `c_in - c_out` is too small for the backend: `1 / (c_in - c_out)` does not fit.
    ConeTooNarrow,
    /// The exponent must lie in 1..=[`crate::MAX_EXPONENT`].
    ExponentOutOfRange,
    /// The aim target is the light's own position.
    TargetAtPosition,
    /// A quad light's edges are not perpendicular (a parallelogram, not a rectangle).
    NotPerpendicular,
    /// The light set holds as many lights as its capacity.
    Full,
}

impl Parameter {
    /// The parameter's name as CONVENTIONS.md writes it, with a short gloss.
    ///
    /// ```
    /// assert_eq!(lightcore::Parameter::Beta.name(), "beta (decay exponent)");
    /// ```
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Parameter::Direction => "d (direction toward the light)",
            Parameter::Position => "p (light position)",
            Parameter::Target => "target (point the spot is aimed at)",
            Parameter::Aim => "aim (direction the spot emits in)",
            Parameter::LightColor => "l (light colour)",
            Parameter::TargetDistance => "g (target distance)",
            Parameter::Beta => "beta (decay exponent)",
            Parameter::InnerCosine => "c_in (cosine of the inner half-angle)",
            Parameter::OuterCosine => "c_out (cosine of the outer half-angle)",
            Parameter::InnerAngle => "inner half-angle of the cone",
            Parameter::OuterAngle => "outer half-angle of the cone",
            Parameter::DiffuseColor => "md (diffuse colour)",
            Parameter::SpecularColor => "ms (specular colour)",
            Parameter::Exponent => "gamma (specular exponent)",
            Parameter::Emission => "Le (emitted colour)",
            Parameter::AmbientColor => "ma (ambient material colour)",
            Parameter::AmbientLight => "La (ambient light colour)",
            Parameter::LightSet => "light set",
            Parameter::Range => "r (light range)",
            Parameter::Up => "up (direction of the sky)",
            Parameter::SkyColor => "sky (hemisphere sky colour)",
            Parameter::GroundColor => "ground (hemisphere ground colour)",
            Parameter::Radius => "R (radius of the light)",
            Parameter::Facing => "facing (direction the light emits toward)",
            Parameter::EdgeU => "u (first edge of the quad light)",
            Parameter::EdgeV => "v (second edge of the quad light)",
        }
    }
}

impl Reason {
    /// What is wrong, as a phrase.
    ///
    /// ```
    /// assert_eq!(lightcore::Reason::Negative.describe(), "must not be negative");
    /// ```
    #[must_use]
    pub const fn describe(self) -> &'static str {
        match self {
            Reason::NotFinite => "must be finite (got NaN or infinity)",
            Reason::Negative => "must not be negative",
            Reason::ZeroLength => "must not have zero length",
            Reason::OutOfRange => "is out of range for this backend",
            Reason::NotPositive => "must be greater than zero",
            Reason::NotADecayExponent => "must be 0, 1 or 2",
            Reason::NotAboveOuterCosine => "must be greater than c_out",
            Reason::NotACosine => "must lie in [-1, 1]",
            Reason::NotAHalfAngle => "must lie between 0 and half a turn (pi radians, 180 degrees)",
            Reason::ConeTooNarrow => "c_in - c_out is too small for this backend",
            Reason::ExponentOutOfRange => "must lie in 1..=1024",
            Reason::TargetAtPosition => "must differ from the light's position",
            Reason::NotPerpendicular => "must be perpendicular to the other edge",
            Reason::Full => "is full",
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.parameter.name(), self.reason.describe())
    }
}

impl core::error::Error for Error {}

pub(crate) const fn err(parameter: Parameter, reason: Reason) -> Error {
    Error { parameter, reason }
}
