//! What the fuzz targets share: numbers and parameters drawn from the fuzzer's bytes, and the
//! properties every shading result must have (CONVENTIONS.md: shading accepts anything and
//! returns a finite, non-negative colour).

use libfuzzer_sys::arbitrary::{Result, Unstructured};
use lightcore::{Illumination, Rgb, Scalar, Vec3};
use lightcore_params::{LightParams, MaterialParams, SpecularParams};
use serde::de::{self, IntoDeserializer};
use serde::Deserialize;

/// Values where the edges are: zero of both signs, units, the cone and decay boundaries, the
/// fixed-point range (±2047, 2^-20, 2^-11), f32's extremes, subnormals, infinities and NaN.
const EDGES: [f32; 24] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    0.9,
    0.8,
    1e-3,
    1.0 / 1_048_576.0, // 2^-20
    1.0 / 2048.0,      // 2^-11
    2047.0,
    2048.0,
    -2048.0,
    1024.0,
    1e6,
    1e30,
    f32::MAX,
    f32::MIN,
    f32::MIN_POSITIVE,
    1e-40, // subnormal
    -1e-40,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::NAN,
];

/// Any `f32`: a quarter of the time an edge value, half the time a moderate value (so that
/// valid lights are common), else any bit pattern.
pub fn number(u: &mut Unstructured) -> Result<f32> {
    Ok(match u.int_in_range(0u8..=3)? {
        0 => EDGES[u.choose_index(EDGES.len())?],
        1 | 2 => f32::from(u.arbitrary::<i16>()?) / 256.0,
        _ => f32::from_bits(u.arbitrary()?),
    })
}

/// Three [`number`]s.
pub fn triple(u: &mut Unstructured) -> Result<[f32; 3]> {
    Ok([number(u)?, number(u)?, number(u)?])
}

/// Any light's parameters, valid or not: `lightcore-params`' own description of each model
/// (its serde form) filled from the fuzzer's bytes by [`Drawn`], so that no model is named
/// here. A model is one byte; each `f32` a [`number`]; an `Option` (a range) absent half
/// the time.
pub fn light_params(u: &mut Unstructured) -> Result<LightParams> {
    LightParams::deserialize(Drawn(u)).map_err(|e| e.0)
}

/// A serde `Deserializer` that draws each value the type asks for from the fuzzer's bytes:
/// the shapes the params crate uses (enums of struct variants, `f32`, small unsigned
/// integers, arrays, options), and nothing else.
pub struct Drawn<'u, 'a>(pub &'u mut Unstructured<'a>);

/// Why [`Drawn`] stopped: the fuzzer's bytes ran out, or the type asked for a shape it does
/// not draw.
#[derive(Debug)]
pub struct DrawError(pub libfuzzer_sys::arbitrary::Error);

impl std::fmt::Display for DrawError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.0.fmt(f)
    }
}

impl std::error::Error for DrawError {}

impl de::Error for DrawError {
    fn custom<T: std::fmt::Display>(_: T) -> Self {
        DrawError(libfuzzer_sys::arbitrary::Error::IncorrectFormat)
    }
}

fn drawn<T>(r: Result<T>) -> std::result::Result<T, DrawError> {
    r.map_err(DrawError)
}

impl<'de> de::Deserializer<'de> for Drawn<'_, '_> {
    type Error = DrawError;

    fn deserialize_any<V: de::Visitor<'de>>(
        self,
        _: V,
    ) -> std::result::Result<V::Value, DrawError> {
        Err(de::Error::custom("a shape Drawn does not draw"))
    }

    fn deserialize_f32<V: de::Visitor<'de>>(
        self,
        v: V,
    ) -> std::result::Result<V::Value, DrawError> {
        v.visit_f32(drawn(number(self.0))?)
    }

    fn deserialize_u8<V: de::Visitor<'de>>(self, v: V) -> std::result::Result<V::Value, DrawError> {
        v.visit_u8(drawn(self.0.arbitrary())?)
    }

    fn deserialize_u16<V: de::Visitor<'de>>(
        self,
        v: V,
    ) -> std::result::Result<V::Value, DrawError> {
        v.visit_u16(drawn(self.0.arbitrary())?)
    }

    fn deserialize_option<V: de::Visitor<'de>>(
        self,
        v: V,
    ) -> std::result::Result<V::Value, DrawError> {
        if drawn(self.0.arbitrary::<bool>())? {
            v.visit_some(self)
        } else {
            v.visit_none()
        }
    }

    fn deserialize_tuple<V: de::Visitor<'de>>(
        self,
        len: usize,
        v: V,
    ) -> std::result::Result<V::Value, DrawError> {
        v.visit_seq(Fields(self.0, len))
    }

    fn deserialize_enum<V: de::Visitor<'de>>(
        self,
        _: &'static str,
        variants: &'static [&'static str],
        v: V,
    ) -> std::result::Result<V::Value, DrawError> {
        let last = u8::try_from(variants.len().saturating_sub(1)).unwrap_or(u8::MAX);
        let index = drawn(self.0.int_in_range(0..=last))?;
        v.visit_enum(Variant(self.0, u32::from(index)))
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 u32 u64 f64 char str string bytes byte_buf unit unit_struct
        newtype_struct seq tuple_struct map struct identifier ignored_any
    }
}

/// `len` values in a row: an array's elements, a variant's fields in their order.
struct Fields<'u, 'a>(&'u mut Unstructured<'a>, usize);

impl<'de> de::SeqAccess<'de> for Fields<'_, '_> {
    type Error = DrawError;

    fn next_element_seed<T: de::DeserializeSeed<'de>>(
        &mut self,
        seed: T,
    ) -> std::result::Result<Option<T::Value>, DrawError> {
        if self.1 == 0 {
            return Ok(None);
        }
        self.1 -= 1;
        seed.deserialize(Drawn(self.0)).map(Some)
    }
}

/// The variant drawn, by its index.
struct Variant<'u, 'a>(&'u mut Unstructured<'a>, u32);

impl<'de, 'u, 'a> de::EnumAccess<'de> for Variant<'u, 'a> {
    type Error = DrawError;
    type Variant = Self;

    fn variant_seed<T: de::DeserializeSeed<'de>>(
        self,
        seed: T,
    ) -> std::result::Result<(T::Value, Self), DrawError> {
        let index: de::value::U32Deserializer<DrawError> = self.1.into_deserializer();
        Ok((seed.deserialize(index)?, self))
    }
}

impl<'de> de::VariantAccess<'de> for Variant<'_, '_> {
    type Error = DrawError;

    fn unit_variant(self) -> std::result::Result<(), DrawError> {
        Ok(())
    }

    fn newtype_variant_seed<T: de::DeserializeSeed<'de>>(
        self,
        seed: T,
    ) -> std::result::Result<T::Value, DrawError> {
        seed.deserialize(Drawn(self.0))
    }

    fn tuple_variant<V: de::Visitor<'de>>(
        self,
        len: usize,
        v: V,
    ) -> std::result::Result<V::Value, DrawError> {
        de::Deserializer::deserialize_tuple(Drawn(self.0), len, v)
    }

    fn struct_variant<V: de::Visitor<'de>>(
        self,
        fields: &'static [&'static str],
        v: V,
    ) -> std::result::Result<V::Value, DrawError> {
        de::Deserializer::deserialize_tuple(Drawn(self.0), fields.len(), v)
    }
}

/// Any material's parameters, valid or not.
pub fn material_params(u: &mut Unstructured) -> Result<MaterialParams> {
    let diffuse = if u.arbitrary()? {
        Some(triple(u)?)
    } else {
        None
    };
    let specular = match u.int_in_range(0u8..=2)? {
        0 => SpecularParams::None,
        1 => SpecularParams::Phong {
            ms: triple(u)?,
            gamma: u.arbitrary()?,
        },
        _ => SpecularParams::Blinn {
            ms: triple(u)?,
            gamma: u.arbitrary()?,
        },
    };
    Ok(MaterialParams {
        diffuse,
        specular,
        emission: triple(u)?,
        ambient: triple(u)?,
    })
}

/// Panics (a finding) unless `v` is finite and non-negative.
pub fn check_value<S: Scalar>(v: S, what: &str) {
    let x = v.to_f64();
    assert!(
        x.is_finite() && x >= 0.0,
        "{what}: {x} is not finite and non-negative"
    );
}

/// Panics unless every channel of `c` is finite and non-negative.
pub fn check_colour<S: Scalar>(c: Rgb<S>, what: &str) {
    for v in [c.r, c.g, c.b] {
        check_value(v, what);
    }
}

/// Panics unless every component of `v` is finite.
pub fn check_finite<S: Scalar>(v: Vec3<S>, what: &str) {
    for x in [v.x, v.y, v.z] {
        assert!(
            x.to_f64().is_finite(),
            "{what}: {} is not finite",
            x.to_f64()
        );
    }
}

/// Panics unless an illumination is as `LightModel::illuminate` promises: a finite direction
/// and a finite, non-negative intensity.
pub fn check_illumination<S: Scalar>(i: Illumination<S>, what: &str) {
    check_finite(i.direction, what);
    check_colour(i.intensity, what);
}
