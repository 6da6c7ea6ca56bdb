//! Exact 32 × 32 → 64-bit products, and the 64-bit shifts and counts around them, for the
//! fixed-point backend; and a long division for the constructors, on cores without a divider.
//!
//! On a core with a long multiply (Cortex-M3/M4/M7 `smull`/`umull`, RISC-V `mulh`, x86_64,
//! wasm32) a widening product is one or two instructions, and these functions are just that.
//! ARMv6-M (Cortex-M0/M0+) and ARMv8-M Baseline have only `muls`, 32 × 32 → 32: there LLVM
//! calls `__aeabi_lmul`, a general 64 × 64 routine of about 80 instructions, for every Q12.20
//! product. There (`cfg(lightcore_short_multiplier)`, set by `build.rs` from the target name)
//! the product is built from four 16 × 16-bit products instead, each exact in 32 bits.
//! These cores have no `clz` either, and shift 64-bit values by a variable amount through
//! calls (`__aeabi_llsl`, `__aeabi_lasr`, `__clzsi2`), so the shifts are written in 32-bit
//! halves there too, and the count of leading zeros (there and on every core without the
//! instruction, `cfg(lightcore_no_clz)`) without a branch. Both forms give the same bits on every input
//! (tested here on the host, where both are compiled), so fixed point stays bit-identical
//! across targets.

/// `steps` more quotient bits of a division by `divisor`, one per step: the quotient so far
/// `q` shifted up and completed, and the new remainder, each numerator bit taken as 0. Needs
/// `rem < divisor ≤ 2^31`, so that `2 rem` fits. A few instructions per bit, for the
/// constructors (the reciprocal of a cone's width, the scaling of an `f32` direction), where
/// a `/` would link a division routine of 0.4 to 1.4 KB on a core without a divider.
pub(crate) const fn long_division(
    mut q: u32,
    mut rem: u32,
    divisor: u32,
    steps: u32,
) -> (u32, u32) {
    let mut i = 0;
    while i < steps {
        rem <<= 1;
        q <<= 1;
        if rem >= divisor {
            rem -= divisor;
            q |= 1;
        }
        i += 1;
    }
    (q, rem)
}

/// `a · b`, exactly.
#[inline(always)]
pub(crate) const fn mul_i32(a: i32, b: i32) -> i64 {
    #[cfg(lightcore_short_multiplier)]
    {
        halves::mul_i32(a, b)
    }
    #[cfg(not(lightcore_short_multiplier))]
    {
        a as i64 * b as i64
    }
}

/// `floor(a · b / 2^32)`, exactly: the product's high word, for `b` in `[0, 2^31)`.
#[inline(always)]
pub(crate) const fn mul_high(a: i32, b: u32) -> i32 {
    #[cfg(lightcore_short_multiplier)]
    {
        halves::mul_high(a, b)
    }
    #[cfg(not(lightcore_short_multiplier))]
    {
        // `b < 2^31`: as a signed word, so that the product is one signed long multiply.
        ((a as i64 * b as i32 as i64) >> 32) as i32
    }
}

/// `a · b`, exactly.
#[inline(always)]
pub(crate) const fn mul_u32(a: u32, b: u32) -> u64 {
    #[cfg(lightcore_short_multiplier)]
    {
        halves::mul_u32(a, b)
    }
    #[cfg(not(lightcore_short_multiplier))]
    {
        a as u64 * b as u64
    }
}

/// `a · b` for `a, b < 2^31` as its two words `(high, low)`.
#[inline(always)]
pub(crate) const fn mul_u31_words(a: u32, b: u32) -> (u32, u32) {
    #[cfg(lightcore_short_multiplier)]
    {
        halves::mul_u31_words(a, b)
    }
    #[cfg(not(lightcore_short_multiplier))]
    {
        let p = a as u64 * b as u64;
        ((p >> 32) as u32, p as u32)
    }
}

/// `floor(a · b / 2^20)` saturated to `i32`: the Q12.20 product.
#[inline(always)]
pub(crate) const fn mul_q20(a: i32, b: i32) -> i32 {
    #[cfg(lightcore_short_multiplier)]
    {
        halves::mul_q20(a, b)
    }
    #[cfg(not(lightcore_short_multiplier))]
    {
        saturate((a as i64 * b as i64) >> 20)
    }
}

/// [`mul_q20`], with the two-product path for operands within 1.375 inlined at the caller
/// where the product is built from halves; the same bits.
#[inline(always)]
pub(crate) const fn mul_q20_near_unit(a: i32, b: i32) -> i32 {
    #[cfg(lightcore_short_multiplier)]
    {
        halves::mul_q20_near_unit(a, b)
    }
    #[cfg(not(lightcore_short_multiplier))]
    {
        mul_q20(a, b)
    }
}

/// [`mul_q20`] for operands in [0, 1] (the caller's promise: clamped cosines and their
/// powers), where the product is built from halves its two-product path with no test; the
/// same bits.
#[inline(always)]
pub(crate) const fn mul_q20_unit_interval(a: i32, b: i32) -> i32 {
    #[cfg(lightcore_short_multiplier)]
    {
        halves::mul_q20_unit(a, b)
    }
    #[cfg(not(lightcore_short_multiplier))]
    {
        mul_q20(a, b)
    }
}

/// The number of leading zeros of `a`: the core's instruction, or on a core without one
/// (`lightcore_no_clz`: there `leading_zeros` is a call of a routine) its words'
/// `counted_leading_zeros`.
#[inline(always)]
pub(crate) const fn leading_zeros(a: u64) -> u32 {
    #[cfg(lightcore_no_clz)]
    {
        let (high, low) = ((a >> 32) as u32, a as u32);
        if high != 0 {
            counted_leading_zeros(high)
        } else {
            32 + counted_leading_zeros(low)
        }
    }
    #[cfg(not(lightcore_no_clz))]
    {
        a.leading_zeros()
    }
}

/// The number of leading zeros of `a`, as [`leading_zeros`] counts them.
#[inline(always)]
pub(crate) const fn leading_zeros_u32(a: u32) -> u32 {
    #[cfg(lightcore_no_clz)]
    {
        counted_leading_zeros(a)
    }
    #[cfg(not(lightcore_no_clz))]
    {
        a.leading_zeros()
    }
}

/// The number of leading zeros of `x` without a count instruction or a branch: `x` smeared
/// to all ones below its top bit, whose position a de Bruijn multiplication and a 32-byte
/// table give (16 instructions on ARMv6-M, where a search by halving five times took about
/// 28: 1678 to 1630 instructions on a point light + Blinn, 2026-12-24).
#[cfg(any(lightcore_no_clz, test))]
#[inline(always)]
const fn counted_leading_zeros(mut x: u32) -> u32 {
    /// A multiplier whose top five bits differ for each `2^(k + 1) − 1` (the constant of
    /// "Bit Twiddling Hacks" for the base-2 logarithm).
    const DE_BRUIJN: u32 = 0x07C4_ACDD;
    /// `31 − k` at the place the multiplication puts `2^(k + 1) − 1`.
    const TABLE: [u8; 32] = {
        let mut t = [0u8; 32];
        let mut k = 0;
        while k < 32 {
            let smeared = if k == 31 {
                u32::MAX
            } else {
                (1u32 << (k + 1)) - 1
            };
            t[(smeared.wrapping_mul(DE_BRUIJN) >> 27) as usize] = 31 - k as u8;
            k += 1;
        }
        t
    };
    if x == 0 {
        return 32;
    }
    x |= x >> 1;
    x |= x >> 2;
    x |= x >> 4;
    x |= x >> 8;
    x |= x >> 16;
    let index = (x.wrapping_mul(DE_BRUIJN) >> 27) as usize;
    // The index is below 32: the guard only keeps a bounds check (and a panic) out.
    if index < TABLE.len() {
        TABLE[index] as u32
    } else {
        0
    }
}

/// The upper 32 bits of `a << s`, for `s` in 0..=63.
#[inline(always)]
pub(crate) const fn upper_after_shift(a: u64, s: u32) -> u32 {
    #[cfg(lightcore_short_multiplier)]
    {
        halves::upper_after_shift(a, s)
    }
    #[cfg(not(lightcore_short_multiplier))]
    {
        ((a << (s & 63)) >> 32) as u32
    }
}

/// `(p + 2^(s−1)) >> s` (`p / 2^s` rounded to nearest, ties up), saturated to `i32`, for `s`
/// in 1..=63.
#[inline(always)]
pub(crate) const fn round_shift(p: i64, s: u32) -> i32 {
    #[cfg(lightcore_short_multiplier)]
    {
        halves::round_shift(p, s)
    }
    #[cfg(not(lightcore_short_multiplier))]
    {
        // floor((p + 2^(s−1)) / 2^s) = floor((floor(p / 2^(s−1)) + 1) / 2), which cannot overflow.
        let v = p >> (s.wrapping_sub(1) & 63);
        saturate((v >> 1) + (v & 1))
    }
}

/// `v` saturated to the `i32` range.
#[cfg(not(lightcore_short_multiplier))]
#[inline(always)]
const fn saturate(v: i64) -> i32 {
    // Not `clamp`: `Ord::clamp` is not a `const fn`.
    if v > i32::MAX as i64 {
        i32::MAX
    } else if v < i32::MIN as i64 {
        i32::MIN
    } else {
        v as i32
    }
}

/// The products from 16-bit halves: `a = ah · 2^16 + al` with `al` in [0, 2^16), so
/// `a · b = ah·bh · 2^32 + (ah·bl + al·bh) · 2^16 + al·bl`, each partial product exact in 32
/// bits (`|ah·bl| ≤ 2^15 · (2^16 − 1) < 2^31`), summed in 64 bits (adds and shifts only).
#[cfg(any(lightcore_short_multiplier, test))]
mod halves {
    #[inline(always)]
    pub(crate) const fn mul_i32(a: i32, b: i32) -> i64 {
        let (ah, al) = (a >> 16, a & 0xFFFF);
        let (bh, bl) = (b >> 16, b & 0xFFFF);
        let low = (al as u32 * bl as u32) as i64;
        let cross = (ah * bl) as i64 + (al * bh) as i64;
        (((ah * bh) as i64) << 32) + (cross << 16) + low
    }

    /// The product as two words, `(high, low)` with `a · b = high · 2^32 + low`, from the
    /// partial products with the low word's carries made explicit: 32-bit adds, where the
    /// 64-bit sum of `mul_i32` is pairs of them.
    #[inline(always)]
    const fn words(a: i32, b: i32) -> (i32, u32) {
        let (ah, al) = (a >> 16, a & 0xFFFF);
        let (bh, bl) = (b >> 16, b & 0xFFFF);
        let (c1, c2) = (ah * bl, al * bh);
        let (low, carry1) = (al as u32 * bl as u32).overflowing_add((c1 as u32) << 16);
        let (low, carry2) = low.overflowing_add((c2 as u32) << 16);
        // |a · b| ≤ 2^62, so the high word cannot overflow.
        let high = (ah * bh)
            .wrapping_add(c1 >> 16)
            .wrapping_add(c2 >> 16)
            .wrapping_add(carry1 as i32 + carry2 as i32);
        (high, low)
    }

    /// The high word of `a · b` for `b` in `[0, 2^31)`, from the partial products without
    /// the low word: `a · b = hh · 2^32 + (hl + lh) · 2^16 + ll`, and with `hl` split at bit 16
    /// (`hl = (hl >> 16) · 2^16 + (hl & 0xFFFF)`) the rest of the middle term,
    /// `lh + (hl & 0xFFFF) + (ll >> 16)`, is unsigned and below `2^31 + 2^17`, so one 32-bit
    /// sum carries it exactly (with `b`'s sign the sum could overflow, hence the domain).
    #[inline(always)]
    pub(crate) const fn mul_high(a: i32, b: u32) -> i32 {
        let (ah, al) = (a >> 16, (a & 0xFFFF) as u32);
        let (bh, bl) = (b >> 16, b & 0xFFFF);
        let hl = ah * bl as i32;
        let middle = al * bh + (hl as u32 & 0xFFFF) + ((al * bl) >> 16);
        (ah * bh as i32) + (hl >> 16) + (middle >> 16) as i32
    }

    #[inline(always)]
    pub(crate) const fn mul_u32(a: u32, b: u32) -> u64 {
        let (ah, al) = (a >> 16, a & 0xFFFF);
        let (bh, bl) = (b >> 16, b & 0xFFFF);
        let cross = (ah * bl) as u64 + (al * bh) as u64;
        (((ah * bh) as u64) << 32) + (cross << 16) + (al * bl) as u64
    }

    /// [`super::mul_u31_words`]: with both operands below `2^31` the halves' cross products
    /// sum within 32 bits (`ah · bl + al · bh < 2^32`), so one carry is left to make.
    #[inline(always)]
    pub(crate) const fn mul_u31_words(a: u32, b: u32) -> (u32, u32) {
        let (ah, al) = (a >> 16, a & 0xFFFF);
        let (bh, bl) = (b >> 16, b & 0xFFFF);
        let cross = ah * bl + al * bh;
        let (low, carry) = (al * bl).overflowing_add(cross << 16);
        (ah * bh + (cross >> 16) + carry as u32, low)
    }

    /// The product as two words ([`words`]), then shifted and saturated in 32 bits: a 64-bit
    /// clamp would be two 64-bit comparisons.
    // Not inlined: this routine at every product costs the Cortex-M0 much flash for a few
    // percent of speed (docs/ARCHITECTURE.md).
    #[inline(never)]
    pub(crate) const fn mul_q20(a: i32, b: i32) -> i32 {
        if within_unit(a) && within_unit(b) {
            return mul_q20_unit(a, b);
        }
        let (high, low) = words(a, b);
        // The result fits i32 exactly when bits 51..=63 of the product are all equal.
        if high >> 19 == high >> 31 {
            (high << 12) | (low >> 20) as i32
        } else if high < 0 {
            i32::MIN
        } else {
            i32::MAX
        }
    }

    /// [`mul_q20`] with its first test and two-product path inline, the rest a call.
    #[inline(always)]
    pub(crate) const fn mul_q20_near_unit(a: i32, b: i32) -> i32 {
        if within_unit(a) && within_unit(b) {
            mul_q20_unit(a, b)
        } else {
            mul_q20(a, b)
        }
    }

    /// The bound of [`mul_q20_unit`]'s operands, 1.375 in Q12.20: above every unit vector's
    /// component, cosine and power of one (most of the per-point products), with the
    /// products below exact in 32 bits.
    const UNIT: i32 = 0x16_0000;

    /// Whether `|a| ≤ UNIT`: one addition and one unsigned comparison.
    #[inline(always)]
    const fn within_unit(a: i32) -> bool {
        a.wrapping_add(UNIT) as u32 <= 2 * UNIT as u32
    }

    /// [`mul_q20`] for `|a|, |b| ≤ UNIT`, from two products instead of four and with no
    /// saturation: `a = ah · 2^10 + al` with `al` in [0, 2^10), so `a · b = p · 2^10 + q` with
    /// `p = ah · b` (`|p| ≤ 1408 · UNIT < 2^31`) and `q = al · b` (`|q| < 2^10 · UNIT`), and
    /// `floor(a · b / 2^20) = floor((p + floor(q / 2^10)) / 2^10)` (the floor of a floor by an
    /// integer is the floor), whose sum is below `1409 · UNIT < 2^31`.
    #[inline(always)]
    pub(crate) const fn mul_q20_unit(a: i32, b: i32) -> i32 {
        let (ah, al) = (a >> 10, a & 0x3FF);
        let (p, q) = (ah * b, al * b);
        (p + (q >> 10)) >> 10
    }

    /// Of the high word, or 32 plus that of the low word.
    #[inline(always)]
    pub(crate) const fn upper_after_shift(a: u64, s: u32) -> u32 {
        let (high, low) = ((a >> 32) as u32, a as u32);
        match s {
            0 => high,
            1..=31 => (high << s) | (low >> (32 - s)),
            _ => low.wrapping_shl(s - 32),
        }
    }

    /// `floor((p + 2^(s−1)) / 2^s) = floor((floor(p / 2^(s−1)) + 1) / 2)`: one arithmetic shift
    /// by `t = s − 1` of the two words, then a halving that rounds.
    #[inline(always)]
    pub(crate) const fn round_shift(p: i64, s: u32) -> i32 {
        let t = s.wrapping_sub(1) & 63;
        let (high, low) = ((p >> 32) as i32, p as u32);
        // v = floor(p / 2^t), as its upper part (v >> 32) and its low word.
        let (upper, word) = match t {
            0 => (high, low),
            1..=31 => (high >> t, ((high as u32) << (32 - t)) | (low >> t)),
            _ => (high >> 31, (high >> (t - 32)) as u32),
        };
        // r = floor((v + 1) / 2) fits i32 exactly when v >> 32 is 0 or −1.
        match upper {
            0 => {
                let r = (word >> 1) + (word & 1);
                if r > i32::MAX as u32 {
                    i32::MAX
                } else {
                    r as i32
                }
            }
            -1 => (((word >> 1) | 0x8000_0000) as i32).saturating_add((word & 1) as i32),
            u if u > 0 => i32::MAX,
            _ => i32::MIN,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::halves;

    /// Edge values and a pseudo-random walk over both signs and every magnitude.
    fn samples() -> impl Iterator<Item = u32> {
        let edges: [u32; 8] = [
            0,
            1,
            2,
            0xFFFF,
            0x1_0000,
            0x7FFF_FFFF,
            0x8000_0000,
            0xFFFF_FFFF,
        ];
        let mut next = crate::number::xorshift(0x9E37_79B9_7F4A_7C15u64);
        let random = (0..4000).map(move |_| {
            let state = next();
            // Vary the magnitude too, so that small values are drawn as often as large ones.
            (state as u32) >> (state >> 59)
        });
        edges
            .into_iter()
            .chain(edges.map(|e| e.wrapping_neg()))
            .chain(random)
    }

    #[test]
    fn halves_give_the_exact_product() {
        for a in samples() {
            for b in samples().step_by(7) {
                assert_eq!(
                    halves::mul_i32(a as i32, b as i32),
                    a as i32 as i64 * b as i32 as i64,
                    "{a:#x} * {b:#x}"
                );
                assert_eq!(
                    halves::mul_u32(a, b),
                    a as u64 * b as u64,
                    "{a:#x} * {b:#x}"
                );
                let a31 = a & 0x7FFF_FFFF;
                let b31 = b & 0x7FFF_FFFF;
                let (high, low) = halves::mul_u31_words(a31, b31);
                let p = a31 as u64 * b31 as u64;
                assert_eq!(
                    (high, low),
                    ((p >> 32) as u32, p as u32),
                    "{a31:#x} * {b31:#x}"
                );
                let high = ((a as i32 as i64 * b31 as i64) >> 32) as i32;
                assert_eq!(halves::mul_high(a as i32, b31), high, "{a:#x} * {b31:#x}");
                let q20 = (a as i32 as i64 * b as i32 as i64) >> 20;
                let q20 = q20.clamp(i32::MIN as i64, i32::MAX as i64) as i32;
                assert_eq!(halves::mul_q20(a as i32, b as i32), q20, "{a:#x} * {b:#x}");
                let near = halves::mul_q20_near_unit(a as i32, b as i32);
                assert_eq!(near, q20, "{a:#x} * {b:#x}");
            }
        }
    }

    #[test]
    fn the_two_product_path_is_exact_at_its_bounds() {
        let edges = [
            0, 1, 0x3FF, 0x400, 0x10_0000, 0x15_FFFF, 0x16_0000, 0x16_0001,
        ];
        let values = edges.iter().flat_map(|&e: &i32| [e, -e, e - 1, 1 - e]);
        for a in values.clone() {
            for b in values.clone() {
                let q20 = ((a as i64 * b as i64) >> 20) as i32;
                assert_eq!(halves::mul_q20(a, b), q20, "{a:#x} * {b:#x}");
            }
        }
        let mut next = crate::number::xorshift(0x2545_F491_4F6C_DD1Du64);
        for _ in 0..200_000 {
            let state = next();
            let within = |v: u32| (v % (2 * 0x16_0000 + 1)) as i32 - 0x16_0000;
            let (a, b) = (within(state as u32), within((state >> 32) as u32));
            let q20 = ((a as i64 * b as i64) >> 20) as i32;
            assert_eq!(halves::mul_q20(a, b), q20, "{a:#x} * {b:#x}");
            assert_eq!(halves::mul_q20_near_unit(a, b), q20, "{a:#x} * {b:#x}");
        }
    }

    /// The de Bruijn count at every top bit (each power of two, the values next to it, all
    /// ones below it) and over the samples.
    #[test]
    fn the_leading_zeros_of_every_top_bit() {
        for k in 0..32 {
            let top = 1u32 << k;
            for v in [top, top | (top - 1), top | 1, top.wrapping_add(top >> 1)] {
                assert_eq!(super::counted_leading_zeros(v), v.leading_zeros(), "{v:#x}");
            }
        }
        for v in samples() {
            assert_eq!(super::counted_leading_zeros(v), v.leading_zeros(), "{v:#x}");
        }
    }

    #[test]
    fn halves_shift_and_count_as_64_bit_integers_do() {
        for a in samples() {
            for b in samples().step_by(61) {
                let wide = ((a as u64) << 32) | b as u64;
                for v in [wide, a as u64, wide >> 13] {
                    assert_eq!(super::leading_zeros(v), v.leading_zeros(), "{v:#x}");
                    for s in 0..64 {
                        assert_eq!(halves::upper_after_shift(v, s), ((v << s) >> 32) as u32);
                    }
                    let p = v as i64;
                    for s in 1..64 {
                        let exact = (p as i128 + (1i128 << (s - 1))) >> s;
                        let expected = exact.clamp(i32::MIN as i128, i32::MAX as i128) as i32;
                        assert_eq!(halves::round_shift(p, s), expected, "{p:#x} >> {s}");
                        assert_eq!(super::round_shift(p, s), expected, "{p:#x} >> {s}");
                    }
                }
            }
        }
    }
}
