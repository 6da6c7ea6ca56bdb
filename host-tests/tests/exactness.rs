//! Wrong results found inside what the constructors accept (the exactness issue), each a named
//! regression test against the f64 reference, in both backends and through every shading path.

use lightcore::{Fx, LightSet, Scalar, Shader, SurfacePoint};
use lightcore_host_tests::params::{LightParams, MaterialParams, SpecularParams};
use lightcore_host_tests::reference::{self, wide};
use lightcore_host_tests::{F32_PLAIN, FX_PLAIN};

/// A Lambert material of diffuse colour `md`.
fn lambert(md: f32) -> MaterialParams {
    MaterialParams {
        diffuse: Some([md; 3]),
        specular: SpecularParams::None,
        emission: [0.0; 3],
        ambient: [0.0; 3],
    }
}

/// One light over material `m` at `x` with normal `n`, seen from `wr`, with no ambient light.
fn one_light(
    light: LightParams,
    m: MaterialParams,
    [x, n, wr]: [[f32; 3]; 3],
) -> lightcore_host_tests::domain::ShadeCase {
    lightcore_host_tests::domain::ShadeCase {
        lights: vec![light],
        ambient_light: [0.0; 3],
        hemisphere: None,
        material: m,
        position: x,
        normal: n,
        view: wr,
    }
}

/// A material with only the specular BRDF `specular`.
fn specular_only(specular: SpecularParams) -> MaterialParams {
    MaterialParams {
        diffuse: None,
        specular,
        emission: [0.0; 3],
        ambient: [0.0; 3],
    }
}

/// The red channel of `LightSet::shade` and `Shader::shade` (which must agree bit for bit)
/// in backend `S`, and the f64 reference.
fn shade<S: Scalar>(
    light: &LightParams,
    m: &MaterialParams,
    x: [f32; 3],
    n: [f32; 3],
    wr: [f32; 3],
) -> (f64, f64) {
    let mut set = LightSet::<S, 1>::new();
    set.push(light.build::<S>().expect("a light the constructors accept"))
        .unwrap();
    let material = m.build::<S>().expect("a valid material");
    let point = SurfacePoint::from_f32(x, n, wr);
    let general = set.shade(&material, &point);
    let prepared = Shader::new(&set, &material).shade(&point);
    assert_eq!(
        general, prepared,
        "LightSet::shade and Shader::shade differ"
    );
    let want = reference::shade(&[*light], [0.0f32; 3], m, wide(x), wide(n), wide(wr));
    (general.r.to_f64(), want[0])
}

/// Asserts that f64 gives more than `at_least` for `light` and material `m` at `[x, n, wr]`
/// (so the case keeps its meaning), and both backends within the plain bounds of it.
fn keeps_the_plain_bounds(
    light: &LightParams,
    m: &MaterialParams,
    [x, n, wr]: [[f32; 3]; 3],
    at_least: f64,
) {
    let (single, want) = shade::<f32>(light, m, x, n, wr);
    let (fixed, _) = shade::<Fx>(light, m, x, n, wr);
    assert!(want > at_least, "{want}");
    within(single, want, F32_PLAIN.base, "f32");
    within(fixed, want, FX_PLAIN.base, "fixed point");
}

/// Asserts `|got − want| ≤ bound · max(1, |want|)`.
fn within(got: f64, want: f64, bound: f64, what: &str) {
    let e = (got - want).abs() / want.abs().max(1.0);
    assert!(
        e <= bound,
        "{what}: got {got}, want {want} (error {e:e}, bound {bound:e})"
    );
}

/// Asserts `|got − want| ≤ bound · want`, naming `what`.
fn relative_within(got: f64, want: f64, bound: f64, what: &str) {
    let e = (got - want).abs() / want;
    assert!(
        e <= bound,
        "{what}: got {got}, want {want} (relative error {e:e})"
    );
}

/// A small quad light went black in fixed point beyond about 2.7 units (and a 2 mm one in
/// f32 beyond 2 units): its solid angle `|Φ|` was measured as `Φ . Φ/|Φ|`, and a `Φ` shorter
/// than the backend's `MIN_DISTANCE` has no direction. It is now a length.
#[test]
fn a_small_or_distant_quad_light_is_not_black() {
    let quad = |edge: f32, g: f32| LightParams::Quad {
        center: [0.0; 3],
        u: [edge, 0.0, 0.0],
        v: [0.0, 0.0, edge],
        color: [1.0; 3],
        g,
    };
    let up = [0.0, 1.0, 0.0];
    for d in [2.0f32, 2.7, 2.8, 5.0, 20.0] {
        let light = quad(0.06, 1.0);
        let x = [0.0, -d, 0.0];
        let n = [0.0, 1.0, 0.0];
        let (fixed, want) = shade::<Fx>(&light, &lambert(1.0), x, n, up);
        within(fixed, want, FX_PLAIN.base, &format!("fixed point at {d}"));
        assert!(fixed > 0.0, "fixed point black at {d}");
        let (single, want) = shade::<f32>(&light, &lambert(1.0), x, n, up);
        within(single, want, F32_PLAIN.base, &format!("f32 at {d}"));
    }
    // 78 degrees off the axis with g = 2.7 (f64 0.176).
    let light = quad(0.06, 2.7);
    let (s, c) = 78f32.to_radians().sin_cos();
    let x = [2.8 * s, -2.8 * c, 0.0];
    let (fixed, want) = shade::<Fx>(&light, &lambert(1.0), x, [-s, c, 0.0], [-s, c, 0.0]);
    within(fixed, want, FX_PLAIN.base, "fixed point off axis");
    assert!(want > 0.1 && fixed > 0.1);
    // A 2 mm quad with g = 2 in f32: lit at 2, black at 2.1 before.
    for d in [2.0f32, 2.1, 3.0] {
        let light = quad(0.002, 2.0);
        let (single, want) = shade::<f32>(&light, &lambert(1.0), [0.0, -d, 0.0], up, up);
        within(
            single,
            want,
            F32_PLAIN.base,
            &format!("2 mm quad in f32 at {d}"),
        );
        assert!(single > 0.1, "2 mm quad black in f32 at {d}");
    }
}

/// A quad light seen small (far, or small) was off by more than the plain bounds: the edges'
/// terms `θ_i ĉ_i` are each about the angle `θ` it spans and cancel to `|Φ| ≈ θ²`, so each
/// rounding came back magnified by `1/θ²`, and in fixed point `|Φ|` fell below the grid
/// before it met `g²/A` (here 1000). Before: f32 3.5e-5 off for a 3.2 × 4.2 quad 1670 away
/// at 40°, fixed point 0.57. Where every edge spans at most 14.4° the flat part of the sum
/// is now the cross product of corner differences computed without cancellation, the rest a
/// short series, kept times a power of four until the last product (now 1e-7 and 4e-4).
#[test]
fn a_quad_light_seen_small_keeps_the_f32_bound() {
    for (edge, d) in [
        (4.0f32, 100.0f32),
        (4.0, 1000.0),
        (3.2, 1670.0),
        (0.01, 2.0),
    ] {
        // g² / A = 1000 (fixed point holds it), and l so that the light gives about 1.
        let g = (1000.0 * edge * edge * 1.3).sqrt();
        let light = LightParams::Quad {
            center: [0.0; 3],
            u: [edge, 0.0, 0.0],
            v: [0.0, 0.0, edge * 1.3],
            color: [(d * d / (g * g)).min(2047.0); 3],
            g,
        };
        for tilt in [0.0f32, 40.0, 75.0] {
            let (s, c) = tilt.to_radians().sin_cos();
            let x = [d * s, -d * c, 0.0];
            let n = [-s, c, 0.0];
            let (single, want) = shade::<f32>(&light, &lambert(1.0), x, n, n);
            within(
                single,
                want,
                F32_PLAIN.base,
                &format!("f32, {edge} at {d}, {tilt}°"),
            );
            let (fixed, want) = shade::<Fx>(&light, &lambert(1.0), x, n, n);
            within(
                fixed,
                want,
                FX_PLAIN.base,
                &format!("fixed, {edge} at {d}, {tilt}°"),
            );
        }
    }
}

/// Beside a long, thin quad (2.3 mm by 129, seen from 18 mm, a case of the whole-domain
/// run, cut by the surface's horizon) fixed point gave nothing (f64 0.0324): its long edges
/// span nearly a half-turn, and the cross products of their nearly opposite corners were
/// shorter than the 2^-11 below which `normalize` refuses a length. They became directions
/// (`area::direction`), but fixed point was still 1.7e-2 off and f32 2.5e-3: the planes of the
/// long edges and the horizon's crossings came from the corners' directions, whose rounding
/// (2^-20, 2^-24) is magnified by the distance to a corner over the distance to the edge, and
/// again by the width over the distance where the two long edges' terms cancel. Both now
/// come from the edge's midpoint and direction (the horizon's edges lie in `n`'s plane), and
/// the case keeps the plain bounds.
#[test]
fn a_point_beside_a_long_thin_quad_keeps_the_bound() {
    let light = LightParams::Quad {
        center: [455.07214, -0.013813019, 304.2985],
        u: [0.0015516281, -0.0016727448, 0.00024032593],
        v: [-94.58075, -88.174095, -3.0153284],
        color: [1.0; 3],
        g: 0.7361069,
    };
    let x = [455.08334, 0.0, 304.2952];
    let n = [-0.23959064, 0.96564865, -0.100590706];
    let (fixed, want) = shade::<Fx>(&light, &lambert(1.0), x, n, n);
    let (single, _) = shade::<f32>(&light, &lambert(1.0), x, n, n);
    assert!(want > 0.03, "{want}");
    within(fixed, want, FX_PLAIN.base, "fixed point beside the quad");
    within(single, want, F32_PLAIN.base, "f32 beside the quad");
}

/// The same cancellation without the horizon: a quad 2000 long and 5 mm wide, far from the
/// origin and turned in its plane, over points 5 cm below it near its middle (within 50 along
/// it, 2 cm across), whose horizon it lies wholly above. With the long edges' planes from the
/// corners f32 was 2.1e-4 off here (fixed point 7.4e-4, within its bound). Further along, the
/// midpoint's own offset rounds by f32's grid at that distance: 3.5e-5 at 200 along.
#[test]
fn a_point_under_the_middle_of_a_long_thin_quad_keeps_the_bound() {
    let (l, w) = (2000.0f32, 0.005f32);
    let light = LightParams::Quad {
        center: [300.25, 40.0, -500.5],
        u: [0.6 * l, 0.0, 0.8 * l],
        v: [-0.8 * w, 0.0, 0.6 * w],
        color: [1.0; 3],
        g: 1.0,
    };
    let up = [0.0, 1.0, 0.0];
    for i in -2..=2 {
        for j in -2..=2 {
            let (along, across) = (i as f32 * 25.0, j as f32 * 0.01);
            let x = [
                300.25 + 0.6 * along - 0.8 * across,
                39.95,
                -500.5 + 0.8 * along + 0.6 * across,
            ];
            let (fixed, want) = shade::<Fx>(&light, &lambert(1.0), x, up, up);
            let (single, _) = shade::<f32>(&light, &lambert(1.0), x, up, up);
            assert!(want > 1e-3, "{want}");
            let at = format!("{along} along, {across} across");
            within(fixed, want, FX_PLAIN.base, &format!("fixed point, {at}"));
            within(single, want, F32_PLAIN.base, &format!("f32, {at}"));
        }
    }
}

/// A sliver seen from thousands of times its width, beside it: its two long edges span less
/// than a right angle each, and their terms cancel to the width over the distance, so each
/// corner's rounding was magnified that much: f32 was 15% off here, cut by the horizon (2 mm
/// by 1000, 105 away), and 1.4e-3 whole above it (2000 by 8 cm, 1700 away). Both are now
/// summed from the short edges' corner differences (cut by the horizon, and the exact
/// difference of its two crossings), which cancel nothing: `QuadLight`'s `sliver_vector`.
/// Asserted relative to the light (1e-5), stricter than the contract's absolute part.
/// Fixed point sums them so too, from the corner differences recomputed from the short edge
/// times `4^k` (a few units of 2^-20 as they are): 3.9% and 0.8% off relative to the light
/// (0 and 38% before, summed plainly). Where the rest is lost is not found yet: a sliver 913
/// by 2.4e-3 seen from 63 beside it keeps 3e-5 in fixed point, its edges on the axes or not.
#[test]
fn a_sliver_seen_from_far_beside_it_keeps_the_bound() {
    let within = |bound: f64| {
        move |got: f64, want: f64, what: &str| {
            let e = (got - want).abs() / want;
            assert!(
                e <= bound,
                "{what}: got {got}, want {want} (relative error {e:e})"
            );
        }
    };
    let (relative, fixed_relative) = (within(1e-5), [within(0.05), within(0.01)]);
    let cut = LightParams::Quad {
        center: [319.18625, 409.61627, 585.4978],
        u: [0.0019445419, -0.0001039505, -0.0003938675],
        v: [183.67915, -257.76794, 974.6081],
        color: [1.0; 3],
        g: 29.614029,
    };
    let (x, n) = (
        [406.35886, 395.97855, 500.76132],
        [0.96331596, 0.049725533, 0.26372242],
    );
    let (single, want) = shade::<f32>(&cut, &lambert(1.0), x, n, n);
    assert!(want > 1e-5, "{want}");
    relative(single, want, "f32, cut by the horizon");
    let (fixed, _) = shade::<lightcore::Fx>(&cut, &lambert(1.0), x, n, n);
    fixed_relative[0](fixed, want, "fixed point, cut by the horizon");
    let whole = LightParams::Quad {
        center: [99.62474, 580.62195, -889.53723],
        u: [585.97, -1217.9668, 1537.337],
        v: [-0.07364941, 0.0084095, 0.034734726],
        color: [1.0; 3],
        g: 40.362743,
    };
    let (x, n) = (
        [9.536743e-6, -802.088, 614.1298],
        [0.041026115, 0.9984112, 0.038619995],
    );
    let (single, want) = shade::<f32>(&whole, &lambert(1.0), x, n, n);
    assert!(want > 1e-5, "{want}");
    relative(single, want, "f32, whole above the horizon");
    let (fixed, _) = shade::<lightcore::Fx>(&whole, &lambert(1.0), x, n, n);
    fixed_relative[1](fixed, want, "fixed point, whole above the horizon");
}

/// A point almost in a large quad's plane, near its middle, the horizon cutting the quad
/// across (the worst fixed-point quad of `differential-report 300000 1 --area`, the light
/// and material made plain): the clipped polygon's horizon edge spans nearly a half-turn, and
/// its plane's side was taken from its ends' `a × b`, which kept too few bits in fixed point
/// for the sign: the edge counted against the light, and the diffuse part was 0 for 2.866
/// (times `g²/A`). Now the side is the horizon's own, from the polygon's winding
/// (`quad::edge_plane`). Asserted relative to the light: 1e-5 in f32, 2^-9 in fixed point.
#[test]
fn a_point_almost_in_a_large_quads_plane_keeps_its_horizon_edge() {
    let light = LightParams::Quad {
        center: [-1023.9997, 724.67566, 197.98961],
        u: [-37.87082, -1838.9388, -898.37555],
        v: [-141.08275, -107.30408, 225.59448],
        color: [1.0; 3],
        g: 1024.0,
    };
    let (x, n) = (
        [-1024.0, 724.67633, 197.98976],
        [0.5089083, -0.031562805, 0.8602419],
    );
    let (single, want) = shade::<f32>(&light, &lambert(1.0), x, n, n);
    let (fixed, _) = shade::<lightcore::Fx>(&light, &lambert(1.0), x, n, n);
    assert!(want > 1.0, "{want}");
    relative_within(single, want, 1e-5, "f32");
    relative_within(fixed, want, 2f64.powi(-9), "fixed point");
}

/// A sliver seen small (every edge within 14.4°, one pair of edges spanning less than a
/// sixteenth of the other's angle: three cases of the whole-domain run, the light and
/// material made plain): the small quad's sum takes `Σ a_i × a_{i+1}` from the cross product of two
/// differences of corners each about the long edge, which cancel to twice the long edge
/// times the short one, so each one's rounding counted `long/short` times: f32 was 5.9e-3,
/// 9.1e-4 and 8.4e-6 off (62 by 4.9e-4 from 1560, 107 by 7e-3 from 1066, 122 by 0.02 from
/// 640), fixed point 36% in the third. A thin quad now takes the sliver's sum first, from
/// its short edges' differences (4.2e-6, 2.3e-8, 5.4e-7; fixed point 9.9e-4). Asserted
/// relative to the light: 1e-5 in f32, 2^-9 in fixed point where the light is above its
/// grid (the first two give 8.8e-7 and 2.7e-5 here).
#[test]
fn a_sliver_seen_small_keeps_the_bound() {
    let cases = [
        (
            [32.232555, 1024.0, 841.74786],
            [-9.373581, -21.295464, -57.521404],
            [0.0004196167, -0.00024986267, 2.3841858e-5],
            4.209737,
            [-100.89106, 0.01129055, -327.60828],
            [-0.27979374, -0.33382225, 0.9001541],
        ),
        (
            [-0.0001745224, 304.88495, -686.6748],
            [0.0062732697, -0.002524376, 0.0019283295],
            [39.998005, 99.40383, 0.005627632],
            9.312005,
            [-794.2217, 487.94025, 0.0008611679],
            [-0.14411831, -0.7673855, -0.6247797],
        ),
        (
            [-2.7656555e-5, -264.45358, 0.0],
            [64.454865, -98.3007, 33.642788],
            [-0.0027236938, -0.00784874, -0.017716408],
            66.385796,
            [513.78357, -62.715992, 324.29263],
            [0.078977585, -0.990819, 0.109731674],
        ),
    ];
    for (i, (center, u, v, g, x, n)) in cases.into_iter().enumerate() {
        let light = LightParams::Quad {
            center,
            u,
            v,
            color: [1.0; 3],
            g,
        };
        let (single, want) = shade::<f32>(&light, &lambert(1.0), x, n, n);
        let (fixed, _) = shade::<lightcore::Fx>(&light, &lambert(1.0), x, n, n);
        assert!(want > 5e-7, "case {i}: {want}");
        relative_within(single, want, 1e-5, &format!("case {i}, f32"));
        if want > 1e-3 {
            relative_within(
                fixed,
                want,
                2f64.powi(-9),
                &format!("case {i}, fixed point"),
            );
        }
    }
}

/// A sliver cut across by the horizon, seen from 200 times its width (4.27 by 7.3e-3, 1.49
/// away; a case of the whole-domain run, the light and material made plain), where `n . Φ`
/// is 4% of `|Φ|`: the clipped sum's short horizon edge, `p1 − p3`, was taken times `4^k`
/// after its rounding, which kept a share of its length (fixed point 10.8% off); it is made
/// from the short edge times `4^k` now, as the other differences are. The long edges meet
/// the horizon at 4.4°, and their crossings, `(up . e) m − (up . m) e`, were as short as
/// that small `up . e` made them (0.06), and so was the horizon edge between them (5.3%
/// off); the near crossing's line is now doubled until the crossing reaches 1/4, and the
/// far crossing is the near one less that edge: 1.7e-3 off, 5.9e-3 since the frame is
/// doubled (1.1e-3 absolute, within the contract, absolute below 1; the whole-domain run's
/// fixed-point quads outside went from 10 to 2 with it). f32 is 3.8e-5 off relative to the
/// light (0.18 here, within its absolute bound; the flat and skew terms cancel,
/// docs/RELIABILITY.md). Asserted: f32 within 1e-4 relative to the light, fixed point the
/// plain bound.
#[test]
fn a_sliver_cut_by_the_horizon_takes_its_horizon_edge_from_the_scaled_width() {
    let light = LightParams::Quad {
        center: [-756.3739, -732.8431, 1024.0],
        u: [-0.0063066483, 0.0026769638, 0.0026197433],
        v: [0.44466305, 3.4609022, -2.4668446],
        color: [1.0; 3],
        g: 7.0,
    };
    let (x, n) = (
        [-757.8126, -732.459, 1024.0],
        [0.17894268, 0.4913435, 0.8523855],
    );
    let (single, want) = shade::<f32>(&light, &lambert(1.0), x, n, n);
    let (fixed, _) = shade::<lightcore::Fx>(&light, &lambert(1.0), x, n, n);
    assert!(want > 1e-2, "{want}");
    relative_within(single, want, 1e-4, "f32");
    within(fixed, want, FX_PLAIN.base, "fixed point");
}

/// Where the mirror ray meets an area light, its highlight is taken in the ray's direction,
/// and that direction was the ray itself, `r = 2 (wr . n) n − wr`, as long as `wr` is: for a
/// view and normal given a few 1e-7 short of unit length (as f32 holds them), `r . r` was
/// 1 − 2e-6 where `r/|r|` gives 1 − 1e-6, and a Phong highlight of exponent 1024 came out
/// 1.1e-3 too dark in f32 (5.4901 for 5.4964, 4.3 times the contract; a case of the
/// whole-domain run, a disk of radius 0.0104 seen from 1.05). It is normalised now, as every
/// other branch's direction is, for the sphere (inside it), the disk and the quad: all four
/// f32 disks outside the whole-domain run came in. Asserted: the contract in both backends
/// (f32 is 1.6e-5 off now, within its allowance for an exponent of 1024).
#[test]
fn a_mirror_ray_that_meets_an_area_light_gives_a_unit_direction() {
    let case = one_light(
        LightParams::Disk {
            center: [-0.92152405, 228.9987, -905.2916],
            facing: [0.96230507, 0.079250336, 0.26017094],
            radius: 0.010386467,
            color: [1.2023706; 3],
            g: 0.055381775,
        },
        specular_only(SpecularParams::Phong {
            ms: [2047.0; 3],
            gamma: 1024,
        }),
        [
            [-0.07960796, 228.51167, -904.903],
            [0.9629202, 0.2096796, 0.16975975],
            [-0.619401, -0.77584267, 0.1200428],
        ],
    );
    keeps_the_contract(&case, "a disk the mirror ray meets", true);
}

/// A disk 2047 in radius seen from 1460 away (a case of the whole-domain run): the
/// representative point of its highlight, the offset plus the rim point, passed fixed
/// point's range on one axis and saturated there, which turned the direction toward it by
/// 4° (4.20 for 4.37 with Phong, 3.7% off). The offset and radius are now halved together
/// while their sum could pass half the range (the quad's point likewise): the contract in
/// both backends.
#[test]
fn the_highlight_of_a_disk_2047_in_radius_keeps_its_direction_in_fixed_point() {
    let case = one_light(
        LightParams::Disk {
            center: [3.2868204, 225.30782, 0.00447464],
            facing: [-0.13969421, 0.16905117, 0.97565746],
            radius: 2047.0,
            color: [0.010293007, 264.55148, 24.66324],
            g: 699.0114,
        },
        MaterialParams {
            diffuse: Some([0.0, 9.417602, 0.0010948181]),
            specular: SpecularParams::Phong {
                ms: [0.000995636, 9.536743e-7, 3.5737581],
                gamma: 1,
            },
            emission: [0.000497818; 3],
            ambient: [0.0; 3],
        },
        [
            [-638.13153, -747.42444, 883.0861],
            [-0.584548, -0.78585625, -0.20182419],
            [-0.012861252, 0.9462061, 0.323308],
        ],
    );
    keeps_the_contract(&case, "a disk 2047 in radius from 1460", true);
}

/// A thin quad seen small from far (0.88 by 0.029, 1200 away; a case of the whole-domain
/// run, its colours kept): summed as a sliver, its long edges' term is the short edges'
/// differences times the long diagonal `b_2 − b_0`, which was a subtraction of two unit
/// corners 7e-4 apart and kept only the bits of their rounding: f32 0.48809 for 0.48814
/// (1.1e-4 off, 4.7 times its bound). The diagonal now comes from its half, `u + v`, as the
/// other differences do: within the plain f32 bound. (Fixed point's factor here, 1.2e-7, is
/// below its grid: the contract's allowance for its quantisation covers it.)
#[test]
fn a_thin_quad_seen_small_from_far_takes_its_diagonal_from_the_corners() {
    let light = LightParams::Quad {
        center: [181.48962, 681.09955, 44.71651],
        u: [0.32403088, 0.4951706, -0.6525898],
        v: [-0.017747879, 0.021137238, 0.0072259903],
        color: [2047.0; 3],
        g: 1.4630604,
    };
    let (x, n, wr) = (
        [1024.0, -169.13806, 8.392334e-5],
        [-0.31067276, 0.28451157, -0.9069376],
        [0.8834448, 0.31025505, -0.35109425],
    );
    let (single, want) = shade::<f32>(&light, &lambert(2047.0), x, n, wr);
    assert!(want > 0.48, "{want}");
    within(single, want, F32_PLAIN.base, "f32");
}

/// A point three widths from a 0.6 by 0.0036 quad, whose horizon cuts the quad across (a
/// case of the whole-domain run, its light and the material's blue kept): the clipped
/// sliver's corners on the horizon come from the long edges' lines through their midpoints,
/// 0.012 from the point, where fixed point kept few bits of the crossings' directions, and
/// its sum was held to the unclipped sum's power of four, none here (the plain sum is kept
/// that near the line): 13.93 for 12.83, 8.6% too bright. With the lines magnified (exactly,
/// by doublings) before the crossings are found, and the clipped sum at its own power of
/// four: within the plain bounds in both backends (0.08% off in fixed point).
#[test]
fn a_sliver_cut_by_the_horizon_near_its_line_takes_its_crossings_from_magnified_lines() {
    let light = LightParams::Quad {
        center: [-35.698532, 680.7305, 62.92588],
        u: [-0.5001335, 0.005785942, -0.32188416],
        v: [0.0005264282, 0.0034484863, -0.00075531006],
        color: [1.6155214; 3],
        g: 0.047607422,
    };
    let (x, n, wr) = (
        [-35.703415, 680.7201, 62.92556],
        [-0.22780037, -0.24312401, -0.9428663],
        [-0.32203293, -0.71898746, 0.6159153],
    );
    keeps_the_plain_bounds(&light, &lambert(2047.0), [x, n, wr], 12.8);
}

/// A 147 by 12 quad seen nearly edge-on from 1024 (a case of the whole-domain run, its light
/// made plain): a sliver by its angles (6.6° by 0.39°) whose `Φ`, 6.7e-5, is a few hundred
/// units of fixed point's grid even times `4^k`, and whose short edges' terms, below the
/// grid, were each rounded down a unit per axis and then taken times `4^k`: 5.028 for 5.189,
/// 3.1% too dark. Made at `64^k` and rounded once (`scaled_bend`): 1.3%; with `k` from the
/// sliver's differences, not held to 1 by its short edge's absolute length
/// (`sliver_doublings`' bounds where the long edges span less than a right angle): 0.07%.
#[test]
fn a_quad_seen_nearly_edge_on_from_far_keeps_its_short_edges_bits() {
    let light = LightParams::Quad {
        center: [-93.93384, 158.51768, -1.8119812e-5],
        u: [74.99352, -30.697258, 122.472725],
        v: [5.6070204, 10.532098, -0.79351234],
        color: [0.32326508; 3],
        g: 713.3523,
    };
    let (x, n, wr) = (
        [-55.489353, 1024.0, -545.7004],
        [-0.16776371, 0.1451292, 0.9750862],
        [-0.09459305, 0.9577837, 0.2714815],
    );
    keeps_the_plain_bounds(&light, &lambert(2047.0), [x, n, wr], 5.18);
}

/// A 0.0019 by 2050 sliver seen from 0.2 beside its long edges, which the horizon cuts (a
/// case of the whole-domain run, its light made plain): its short edges are a thousand away,
/// their differences a few units of the grid, and the power of four they allowed (`4^8`)
/// took the unclipped sum, `Φ` about `π` times the width over the distance, past fixed
/// point's range: its direction, which the highlight takes, turned by 10° (0.302 for 0.453
/// here, 33% too dark). One power less until the sum is within range: the contract in both
/// backends (0.07% off in fixed point).
#[test]
fn a_sliver_seen_from_near_keeps_its_vector_irradiance_within_range() {
    let case = one_light(
        LightParams::Quad {
            center: [0.03383732, -955.577, 260.15488],
            u: [0.0009737015, -0.0016107559, 0.00038719177],
            v: [-142.61327, 394.8733, 2003.4834],
            color: [1.0; 3],
            g: 8.356658,
        },
        specular_only(SpecularParams::Blinn {
            ms: [1.0; 3],
            gamma: 31,
        }),
        [
            [-9.536743e-7, -955.61584, 260.35477],
            [-0.53302, -0.3987856, -0.7462301],
            [-0.761611, -0.6344309, 0.1320858],
        ],
    );
    keeps_the_contract(&case, "a sliver seen from near, cut by the horizon", true);
}

/// A 0.1 by 17 quad 1.2 away, cut across by the horizon (a case of the whole-domain run, its
/// light made plain): its short edge spans 4.8°, the horizon's edge between the long edges'
/// crossings a few degrees, and the plain clipped sum of its four edges, the long ones
/// nearly opposite, kept 1.6e-5 of f32's bits. Summed as a clipped sliver wherever the
/// horizon's edge spans at most 14.4° (as a quad seen small), not 2.5°: 2e-6 (fixed point
/// 1.6e-4, 9.3e-5 before: within its bound either way).
#[test]
fn a_sliver_cut_by_the_horizon_a_few_degrees_across_is_summed_as_a_sliver() {
    let light = LightParams::Quad {
        center: [-278.5921, -0.29581642, 7.2896423],
        u: [0.03806591, -0.09329033, -0.003484726],
        v: [-2.2428837, -1.5413465, 16.764519],
        color: [1.0; 3],
        g: 1.2274494,
    };
    let (x, n, wr) = (
        [-279.81424, 8.583069e-6, 7.375786],
        [-0.017069817, -0.95930195, -0.28186703],
        [-0.97741795, -0.2025814, -0.060129166],
    );
    keeps_the_plain_bounds(&light, &lambert(2047.0), [x, n, wr], 30.0);
}

/// A 10 by 253 quad 1160 away, cut across by the horizon (the case of the deterministic
/// `differential-report 1000000 1 --area` furthest outside in fixed point, 6.4 times the
/// bound, its light and material as there): its kept part lies near the horizon, so `n . Φ`
/// is about 50 units of fixed point's grid at the clipped sliver's doublings. Two causes:
/// the clipped sliver was held to a sliver seen from near's doublings though its kept long
/// edges span a few degrees (`far`), and `n . Φ` rounded each of its three products down,
/// up to three units below. Fixed point was 3.7% too dark; with the doublings 0.9%, with
/// `n . Φ` rounded once (`dot_rounded`) 0.4%, within the contract.
#[test]
fn a_far_quad_cut_by_the_horizon_keeps_its_bits_in_fixed_point() {
    let case = one_light(
        LightParams::Quad {
            center: [-1.2397766e-5, 0.0, -890.3233],
            u: [-8.772722, 4.038144, -2.6713686],
            v: [50.472313, -51.442024, -243.51186],
            color: [7.5905704, 435.63025, 0.0],
            g: 671.98364,
        },
        lambert(17.583078),
        [
            [90.52102, -1024.0, -351.72073],
            [0.8738165, -0.18156719, -0.4510851],
            [-0.16931152, 0.9524355, 0.25337887],
        ],
    );
    keeps_the_contract(&case, "a far quad cut by the horizon", true);
}

/// A sliver seen from near, beside its long edges (two cases of the whole-domain run, with
/// the light and material made plain): each long edge spans more than a right angle, its term
/// `π ĉ − (θ'/sin θ') a × b`, and the two planes' normals `ĉ`, nearly opposite, cancel to the
/// width over the distance. Summed as they were, f32 kept only the bits that cancellation
/// leaves: 4.7% off in both cases (0.003140 for 0.003294; 6.39e-7 for 6.11e-7); 5e-7 and
/// 2e-7 now, with `ĉ_1 + ĉ_3` from the edges' line and the short edge
/// without cancellation (`quad::opposite_planes`) and the corners' terms from their
/// differences, as for a sliver seen from far (`sliver_sum`). Asserted relative to the
/// light (1e-5). Fixed point, summed the same way with its differences and `W` times `4^k`,
/// is 0.32% off in the first case (0 before, summed plainly); the second's 6.1e-7 is below
/// its grid.
#[test]
fn a_sliver_seen_from_near_beside_it_keeps_the_f32_bound() {
    let cases = [
        (
            // 913 by 5e-4, 64 away, the long edges spanning 164° each.
            LightParams::Quad {
                center: [-928.2815, 676.2148, -493.4322],
                u: [835.21313, 178.31712, 322.7699],
                v: [-0.00016021729, 0.00043964386, 0.0001707077],
                color: [1.0; 3],
                g: 24.68372,
            },
            [-927.16785, 613.0863, -481.32886],
            [-0.35816383, 0.49956894, 0.78876495],
        ),
        (
            // 2047 by 5e-4, 354 away, 142° each.
            LightParams::Quad {
                center: [1024.0, -76.13974, -0.00048065186],
                u: [0.00016117096, -0.00028896332, 0.0003604889],
                v: [1891.7393, 740.8218, -250.42892],
                color: [1.0; 3],
                g: 0.64099216,
            },
            [879.1832, 0.39034176, 314.08038],
            [-0.6745548, -0.114873886, -0.72923183],
        ),
    ];
    for (i, (light, x, n)) in cases.iter().enumerate() {
        let (single, want) = shade::<f32>(light, &lambert(1.0), *x, *n, *n);
        assert!(want > 1e-7, "{want}");
        let e = (single - want).abs() / want;
        assert!(
            e <= 1e-5,
            "case {i}: got {single}, want {want} (relative error {e:e})"
        );
        let (fixed, _) = shade::<lightcore::Fx>(light, &lambert(1.0), *x, *n, *n);
        let bound = [0.005 * want, 2f64.powi(-20)][i];
        assert!(
            (fixed - want).abs() <= bound,
            "case {i}: fixed point {fixed}, want {want}"
        );
    }
}

/// `LightSet::shade` saturated `l · (g/d)^beta` at 2048 before the BRDF in fixed point: a
/// point light `l = 50, g = 10, beta = 2` at distance 1 over `md = 0.1` gave 204.8, not 500.
/// It now adds `(l · md) · (k · cos)`, as `Shader` does.
#[test]
fn a_strong_light_over_a_dark_material_is_not_clipped_before_the_brdf() {
    let light = LightParams::Point {
        position: [0.0, 1.0, 0.0],
        color: [50.0; 3],
        beta: 2,
        g: 10.0,
        range: None,
    };
    let up = [0.0, 1.0, 0.0];
    let (fixed, want) = shade::<Fx>(&light, &lambert(0.1), [0.0; 3], up, up);
    within(fixed, want, FX_PLAIN.base, "fixed point");
    let (single, want) = shade::<f32>(&light, &lambert(0.1), [0.0; 3], up, up);
    within(single, want, F32_PLAIN.base, "f32");
    assert!((want - 500.0).abs() < 1e-4, "the reference gives {want}");
}

/// Where `(g/d)^beta` itself exceeds fixed point's range, the decay saturated before any
/// product: `l = 0.01, g = 100, beta = 2` at distance 1 (a decay of 10^4) over `md = 0.5` gave
/// 0.01 · 2048 · 0.5 = 10.24, not 50; a light product `l * md` beyond 2048 (`l = 100` over
/// `md = 100`) saturated before the cosine. The decay's power of two beyond the range and the
/// colour product's are now applied by the last product only.
#[test]
fn a_decay_or_colour_product_beyond_the_range_is_not_clipped_before_the_last_product() {
    let up = [0.0, 1.0, 0.0];
    let near = LightParams::Point {
        position: [0.0, 1.0, 0.0],
        color: [0.01; 3],
        beta: 2,
        g: 100.0,
        range: None,
    };
    let (fixed, want) = shade::<Fx>(&near, &lambert(0.5), [0.0; 3], up, up);
    assert!((want - 50.0).abs() < 1e-3, "the reference gives {want}");
    within(fixed, want, FX_PLAIN.base, "a decay of 10^4 in fixed point");
    // 60 degrees off the normal: cos = 0.5, so l · md · cos = 100 · 100 · 0.5 = 5000, which
    // saturates, while over md = 10 it is 500, which must not.
    let slanted = LightParams::Directional {
        toward: [0.0, 1.0, 3f32.sqrt()],
        color: [100.0; 3],
    };
    let (fixed, want) = shade::<Fx>(&slanted, &lambert(10.0), [0.0; 3], up, up);
    assert!((want - 500.0).abs() < 1e-2, "the reference gives {want}");
    within(fixed, want, FX_PLAIN.base, "l * md = 1000 in fixed point");
    let (fixed, _) = shade::<Fx>(&slanted, &lambert(100.0), [0.0; 3], up, up);
    assert_eq!(fixed, Fx::MAX.to_f64(), "5000 saturates at the top");
    // Very near (a decay of 2^26) a dim light still shades as bright as it is: 2^-18 · 2^26.
    let very_near = LightParams::Point {
        position: [0.0, 1.0 / 1024.0, 0.0],
        color: [1.0 / 65536.0; 3],
        beta: 2,
        g: 8.0,
        range: None,
    };
    let (fixed, want) = shade::<Fx>(&very_near, &lambert(0.25), [0.0; 3], up, up);
    assert!((want - 256.0).abs() < 1e-3, "the reference gives {want}");
    within(fixed, want, FX_PLAIN.base, "a decay of 2^26 in fixed point");
}

/// A sphere light over a Blinn (or Phong) material, seen from `x = 0` with centre `(0, d, 0)`:
/// the red channel in fixed point and f32 (both paths agreeing) and the f64 reference.
fn sphere_highlight(
    r: f32,
    d: f32,
    g: f32,
    spec: SpecularParams,
    n: [f32; 3],
    wr: [f32; 3],
) -> (f64, f64, f64) {
    let light = LightParams::Sphere {
        center: [0.0, d, 0.0],
        radius: r,
        color: [1.0; 3],
        g,
    };
    let m = MaterialParams {
        diffuse: Some([1.0; 3]),
        specular: spec,
        emission: [0.0; 3],
        ambient: [0.0; 3],
    };
    let (fixed, want) = shade::<Fx>(&light, &m, [0.0; 3], n, wr);
    let (single, _) = shade::<f32>(&light, &m, [0.0; 3], n, wr);
    (fixed, single, want)
}

/// Inside a sphere light the mirror ray meets the light in every direction, but the
/// representative point was the ray's point nearest the centre: behind the view it was x
/// itself, a zero direction, which gave Blinn `n . wr` (and the f64 reference too); and seen
/// from just outside the surface, facing away, the nearest point was too near x for fixed
/// point to find a direction, and the highlight came back whole. Now the representative point
/// is along the mirror ray inside, and toward the centre where it is too near.
#[test]
fn a_point_inside_or_at_a_sphere_light_gets_its_highlight_from_the_mirror_ray() {
    let blinn = SpecularParams::Blinn {
        ms: [1.0; 3],
        gamma: 32,
    };
    let phong = SpecularParams::Phong {
        ms: [1.0; 3],
        gamma: 32,
    };
    // Just outside (d = 1.0001 R), facing away, looking away: f64 gives no highlight.
    let down = [0.0, -1.0, 0.0];
    let (fixed, single, want) = sphere_highlight(1.0, 1.0001, 2.0, blinn, down, down);
    assert!(want.abs() < 1e-9, "the reference gives {want}");
    within(
        fixed,
        want,
        FX_PLAIN.base,
        "fixed point just outside, facing away",
    );
    within(
        single,
        want,
        F32_PLAIN.base,
        "f32 just outside, facing away",
    );
    // Inside, at 0.3 R and 0.9 R from the centre, views on both sides of the normal.
    for (r, d, g) in [
        (1.25f32, 0.375f32, 14.5f32),
        (1.25, 1.125, 7.25),
        (2.0, 0.6, 3.0),
    ] {
        for spec in [blinn, phong] {
            for (n, wr) in [
                ([0.0, 1.0, 0.0], [0.6, 0.8, 0.0]),
                ([0.6, -0.8, 0.0], [0.0, 0.6, -0.8]),
                ([0.0, 0.0, 1.0], [0.0, -0.6, 0.8]),
            ] {
                let (fixed, single, want) = sphere_highlight(r, d, g, spec, n, wr);
                let what = format!("R {r}, d {d}, {spec:?}, n {n:?}, wr {wr:?}");
                within(
                    fixed,
                    want,
                    FX_PLAIN.base,
                    &format!("fixed point inside: {what}"),
                );
                within(single, want, F32_PLAIN.base, &format!("f32 inside: {what}"));
            }
        }
    }
}

/// Asserts that fixed point keeps the contract on `case` ([`contract_share`]), and f32 its
/// own where `f32_too`.
fn keeps_the_contract(case: &lightcore_host_tests::domain::ShadeCase, what: &str, f32_too: bool) {
    use lightcore_host_tests::measure::contract_share;
    let (fixed, got, want) = contract_share::<Fx>(case);
    assert!(
        fixed <= 1.0,
        "fixed point, {what}: {got:?} for {want:?} ({fixed:.2} of the bound)"
    );
    if f32_too {
        let (single, got, want) = contract_share::<f32>(case);
        assert!(
            single <= 1.0,
            "f32, {what}: {got:?} for {want:?} ({single:.2} of the bound)"
        );
    }
}

/// The highlights of the tests of lights seen from near: Phong 12 and Blinn 32.
const PHONG_AND_BLINN: [SpecularParams; 2] = [
    SpecularParams::Phong {
        ms: [1.0; 3],
        gamma: 12,
    },
    SpecularParams::Blinn {
        ms: [1.0; 3],
        gamma: 32,
    },
];

/// A small sphere light seen from near it (R = 2^-11, the smallest radius, at d = 1.35 R,
/// covering 48 degrees around its centre) lost its highlight in fixed point: the sphere's
/// point nearest the mirror ray, a third of 2^-11 from x, was too near x for a direction,
/// and the direction toward the centre stood in for it (1/6.5 of the highlight in the case
/// the differential test drew, at Phong 12; here 0.549 for 0.632 with the diffuse part). It
/// is now found in lengths
/// over d (`lx` and `sin α`), where it is far enough from x whatever the sphere's size.
#[test]
fn a_small_sphere_light_seen_from_near_it_keeps_its_highlight() {
    let r = 1.0 / 2048.0;
    let (n, wr) = ([0.0, 1.0, 0.0], [0.866_025_4, 0.5, 0.0]); // the mirror ray 60° off the axis
    for spec in PHONG_AND_BLINN {
        for scale in [1.0f32, 3.0, 100.0] {
            let (fixed, single, want) =
                sphere_highlight(r * scale, 1.35 * r * scale, r * scale, spec, n, wr);
            let what = format!("R {}, {spec:?}", r * scale);
            within(fixed, want, FX_PLAIN.base, &format!("fixed point: {what}"));
            within(single, want, F32_PLAIN.base, &format!("f32: {what}"));
        }
    }
}

/// A point nearer a sphere light's centre than the backend's smallest distance (2^-11 in
/// fixed point) received nothing, as at the centre itself, although it is inside the sphere
/// like any other: 0.0002 from the centre of a sphere of radius 1 it was 0 in fixed point.
/// Its direction toward the centre now comes from the offset magnified 1024 times.
#[test]
fn a_point_near_a_sphere_lights_centre_is_lit_as_inside_it() {
    let blinn = SpecularParams::Blinn {
        ms: [1.0; 3],
        gamma: 32,
    };
    let (n, wr) = ([0.0, 1.0, 0.0], [0.6, 0.8, 0.0]);
    for (r, d) in [(1.0f32, 0.0002f32), (0.01, 0.0004)] {
        let (fixed, single, want) = sphere_highlight(r, d, 2.0 * r, blinn, n, wr);
        let what = format!("R {r}, {d} from the centre");
        within(fixed, want, FX_PLAIN.base, &format!("fixed point: {what}"));
        within(single, want, F32_PLAIN.base, &format!("f32: {what}"));
    }
    // Below f32's smallest distance: 2^-23 from the centre of the smallest sphere.
    let r = 1.0 / 2048.0;
    let (_, single, want) = sphere_highlight(r, 1.0 / 8_388_608.0, r, blinn, n, wr);
    within(single, want, F32_PLAIN.base, "f32: 2^-23 from the centre");
}

/// A sphere light much nearer than its `g` saturated its strength `(g/d)²` at 2048 before the
/// cosine and the highlight in fixed point (R = 0.05, g = 19.5 at 0.05: 43 894 in f64, 591 in
/// fixed point); its power of two beyond the range is now applied last, as a point light's is.
#[test]
fn a_near_sphere_light_is_not_clipped_before_the_last_product() {
    let blinn = SpecularParams::Blinn {
        ms: [1.0; 3],
        gamma: 1,
    };
    let (n, wr) = ([0.0, 1.0, 0.0], [0.6, 0.8, 0.0]);
    let light = LightParams::Sphere {
        center: [0.0, 0.5, 0.0],
        radius: 0.05,
        color: [0.01; 3],
        g: 10.0,
    };
    let m = MaterialParams {
        diffuse: Some([0.25; 3]),
        specular: SpecularParams::None,
        emission: [0.0; 3],
        ambient: [0.0; 3],
    };
    // (g/d)² = 400 fits; the same at a tenth of the distance is 40 000, which does not.
    let (fixed, want) = shade::<Fx>(&light, &m, [0.0; 3], n, wr);
    within(fixed, want, FX_PLAIN.base, "(g/d)^2 = 400");
    let near = LightParams::Sphere {
        center: [0.0, 0.1, 0.0],
        radius: 0.05,
        color: [0.001; 3],
        g: 20.0,
    };
    let (fixed, want) = shade::<Fx>(&near, &m, [0.0; 3], n, wr);
    assert!((want - 10.0).abs() < 1e-2, "the reference gives {want}"); // 0.001 · 40 000 · 0.25
    within(
        fixed,
        want,
        FX_PLAIN.base,
        "(g/d)^2 = 40 000 in fixed point",
    );
    let (fixed, _, want) = sphere_highlight(0.05, 0.050002, 19.5, blinn, n, wr);
    assert!(want > 2048.0);
    assert_eq!(
        fixed,
        Fx::MAX.to_f64(),
        "saturated at the top, not clipped below it"
    );
}

/// The disk: radius 2.82, g = 21.2, its centre 4.94 away, whose highlight (14.128 in
/// f64 and f32) was 0 in fixed point. Not reproduced since the one-kernel rewrite; kept over a
/// sweep of tilts of the disk, the normal and the view around the mirror direction, both
/// specular BRDFs and exponents 1 to 1024, within the asserted fixed-point bound.
#[test]
fn the_disk_highlight_is_there_in_fixed_point() {
    use lightcore_host_tests::reference::{Amplified, amplification};
    let mut worst = 0.0f64;
    for tilt in [0.0f32, 0.3, 0.7, 1.2] {
        for lean in [0.0f32, 0.4, 0.9] {
            for gamma in [1u16, 8, 32, 256, 1024] {
                for blinn in [false, true] {
                    let light = LightParams::Disk {
                        center: [0.0, 4.94, 0.0],
                        facing: [tilt.sin(), -tilt.cos(), 0.0],
                        radius: 2.82,
                        color: [1.0; 3],
                        g: 21.2,
                    };
                    let ms = [1.0; 3];
                    let m = MaterialParams {
                        diffuse: None,
                        specular: if blinn {
                            SpecularParams::Blinn { ms, gamma }
                        } else {
                            SpecularParams::Phong { ms, gamma }
                        },
                        emission: [0.0; 3],
                        ambient: [0.0; 3],
                    };
                    let n = [lean.sin(), lean.cos(), 0.0];
                    // The view: the mirror of the direction to the centre, so the highlight is seen.
                    let c = n[1];
                    let wr = [2.0 * c * n[0], 2.0 * c * n[1] - 1.0, 0.0];
                    let (fixed, want) = shade::<Fx>(&light, &m, [0.0; 3], n, wr);
                    let a = amplification(Amplified::Shade(&[light], &m, [0.0; 3]));
                    let allowed = FX_PLAIN.base * want.abs().max(1.0) + 4.0 / 1_048_576.0 * a;
                    let used = (fixed - want).abs() / allowed;
                    assert!(
                        used <= 1.0,
                        "tilt {tilt}, lean {lean}, gamma {gamma}, blinn {blinn}: fixed {fixed}, f64 {want}"
                    );
                    assert!(
                        want <= 0.0 || fixed > 0.0,
                        "a highlight of {want} is 0 in fixed point"
                    );
                    worst = worst.max(used);
                }
            }
        }
    }
    println!("largest share of the bound: {worst:.3}");
}

/// The highlight of a weak area light seen at a grazing view lost its low bits in fixed point:
/// Blinn's normalisation `f / (f + Ω/Ω_n)` multiplied the strength by `f = n . wr` (at least
/// 1/16) before dividing by `f + Ω/Ω_n`, so a strength of 49 units of 2^-20 came back as 32.
/// Times a bright light and specular colour that was 2.7 times the bound (differential-report's
/// worst Blinn sphere: 70.6 for 108, a sphere 0.009 in radius 935 away). It now multiplies
/// by `f / sqrt(f + Ω/Ω_n)` first, at most `sqrt f`, then by `1 / sqrt(f + Ω/Ω_n)`.
#[test]
fn a_weak_area_lights_highlight_at_a_grazing_view_keeps_its_bits() {
    use lightcore_host_tests::domain::ShadeCase;
    use lightcore_host_tests::params::HemisphereParams;
    let case = ShadeCase {
        lights: vec![LightParams::Sphere {
            center: [-0.029_625_893, -9.536_743e-7, -1.073_885_9],
            radius: 0.009_094_238,
            color: [0.001_109_123_2, 0.266_183_85, 2047.0],
            g: 6.389_192_6,
        }],
        ambient_light: [0.0; 3],
        hemisphere: Some(HemisphereParams {
            sky: [0.342_134_48, 0.051_568_03, 54.709_175],
            ground: [9.536_743e-7, 2047.0, 0.003_956_794_7],
            up: [-41.541_134, 37.446_8, -138.204_97],
        }),
        material: MaterialParams {
            diffuse: None,
            specular: SpecularParams::Blinn {
                ms: [0.492_742_54, 9.536_743e-7, 1_130.119_9],
                gamma: 1024,
            },
            emission: [0.033_016_205, 0.0, 0.001_854_896_5],
            ambient: [9.536_743e-7, 6.484_985e-5, 9.536_743e-7],
        },
        position: [68.252_41, 894.282_7, -265.503_14],
        normal: [0.573_187_8, 0.150_133_13, 0.805_553_44],
        view: [0.122_616_77, 0.969_314_6, -0.213_061_33],
    };
    keeps_the_contract(&case, "the grazing view of a far sphere", true);
}

/// A small sphere or disk light across the horizon of the point was dark in fixed point: the
/// horizon's wrap `(c + s)² / (4 s)` squared `c + s`, at most `2 sin α`, first, which
/// underflows Q12.20 for a light under about 2^-10 across as seen (a disk 0.0049 in radius
/// 10.5 away gave 0 for 0.030 in a case of the whole-domain run; here 0 for 3.375 at 10 with
/// `g = 1000`, 14 times the bound). It now takes `(c + s)/s`, at most 2, first: as
/// `(c + s) · (1/s)`, and below 2^-11 across, where `1/s` is beyond Q12.20 (it saturated: the
/// wrap was too narrow, 0.0198 for 0.0299 in that case), by a division by `s`.
#[test]
fn a_small_light_across_the_horizon_is_not_dark_in_fixed_point() {
    use lightcore_host_tests::domain::ShadeCase;
    for radius in [0.003f32, 0.006, 0.012] {
        // The light 10 away along x; the normal tilted from y by up to half its angular radius.
        for tilt in [-0.5f32, 0.0, 0.5] {
            let a = tilt * radius / 10.0;
            let lights = [
                LightParams::Sphere {
                    center: [10.0, 0.0, 0.0],
                    radius,
                    color: [1.0; 3],
                    g: 1000.0,
                },
                LightParams::Disk {
                    center: [10.0, 0.0, 0.0],
                    facing: [-1.0, 0.0, 0.0],
                    radius,
                    color: [1.0; 3],
                    g: 1000.0,
                },
            ];
            for light in lights {
                let case = ShadeCase {
                    lights: vec![light],
                    ambient_light: [0.0; 3],
                    hemisphere: None,
                    material: lambert(1.0),
                    position: [0.0; 3],
                    normal: [a.sin(), a.cos(), 0.0],
                    view: [0.0, 1.0, 0.0],
                };
                keeps_the_contract(&case, &format!("R {radius}, tilt {tilt}, {light:?}"), true);
            }
        }
    }
}

/// A disk 2047 in radius across the horizon of the point was dark in fixed point (a case of
/// the whole-domain run: 464 for f64's 613; here 0.1220 for 0.1255 at 500, 60°): `1/sin α`
/// went through `h = sqrt(d² + R²)`, which is beyond Q12.20 for such a disk (up to 5000) and
/// saturated, so the horizon's wrap was too narrow. It now goes through
/// `h/R = (d/h)(d/R) + R/h`.
#[test]
fn a_disk_beyond_the_fixed_point_range_across_the_horizon_is_not_dark() {
    let light = LightParams::Disk {
        center: [0.0; 3],
        facing: [0.0, -1.0, 0.0],
        radius: 2047.0,
        color: [1.0; 3],
        g: 1000.0,
    };
    for (d, tilt) in [
        (500.0f32, 60.0f32),
        (1000.0, 70.0),
        (1766.0, 80.0),
        (200.0, 85.0),
    ] {
        let (s, c) = tilt.to_radians().sin_cos();
        let x = [0.0, -d, 0.0];
        let n = [s, c, 0.0];
        let (fixed, want) = shade::<Fx>(&light, &lambert(1.0), x, n, n);
        within(
            fixed,
            want,
            FX_PLAIN.base,
            &format!("fixed point at {d}, {tilt}°"),
        );
        let (single, want) = shade::<f32>(&light, &lambert(1.0), x, n, n);
        within(
            single,
            want,
            F32_PLAIN.base,
            &format!("f32 at {d}, {tilt}°"),
        );
    }
}

/// A small quad with a far `g`, seen from close by, was clipped in fixed point before the
/// BRDF: `g²/A · ∫ cos dω` (here 1600 · 3.0) passed Q12.20's 2048 (204.8 for 486.7 over
/// `md = 0.1`, 0.01 below; a whole-domain case gave 543 for f64's 922). Its power of two now
/// goes to the last product, as a point light's decay does.
#[test]
fn a_close_quad_light_with_a_far_g_is_not_clipped_before_the_last_product() {
    let light = LightParams::Quad {
        center: [0.0; 3],
        u: [0.1, 0.0, 0.0],
        v: [0.0, 0.0, 0.1],
        color: [1.0; 3],
        g: 4.0,
    };
    for (h, md) in [(0.01f32, 0.1f32), (0.02, 0.2), (0.05, 0.01)] {
        let x = [0.0, -h, 0.0];
        let up = [0.0, 1.0, 0.0];
        let (fixed, want) = shade::<Fx>(&light, &lambert(md), x, up, up);
        assert!(want > 10.0, "{want}");
        within(
            fixed,
            want,
            FX_PLAIN.base,
            &format!("fixed point {h} below"),
        );
        let (single, want) = shade::<f32>(&light, &lambert(md), x, up, up);
        within(single, want, F32_PLAIN.base, &format!("f32 {h} below"));
    }
}

/// A sphere, disk or quad light more than 2047 from the point (coordinates within 1024 put
/// lights up to 3547 away, a quad's corners further) was wrong in fixed point: the disk's
/// `d`, `h` and height over its plane saturated at Q12.20's top, so a disk 2400 away was 1.6
/// times too bright (a whole-domain case: 1.77e-3 for f64's 1.08e-3), the sphere's
/// `1/sin α = d/R` saturated, so its horizon wrap was too narrow, and a quad's far corners
/// saturated, so it was half as bright. Lengths from `c − x` are now taken from its half there.
#[test]
fn an_area_light_beyond_2047_is_neither_too_bright_nor_too_narrow() {
    let disk = |radius: f32| LightParams::Disk {
        center: [-1000.0; 3],
        facing: [1.0; 3],
        radius,
        color: [1.0; 3],
        g: 1000.0,
    };
    let sphere = |radius: f32| LightParams::Sphere {
        center: [-1000.0; 3],
        radius,
        color: [1.0; 3],
        g: 1000.0,
    };
    // Facing x, its corners up to 2750 from it on an axis.
    let quad = |scale: f32| LightParams::Quad {
        center: [-1000.0; 3],
        u: [scale, -scale, 0.0],
        v: [0.5 * scale, 0.5 * scale, -scale],
        color: [1.0; 3],
        g: 1000.0,
    };
    let x = [1000.0, 1000.0, 1000.0];
    let toward = -(1.0f32 / 3.0).sqrt();
    // Facing the light, and with the light at the horizon (n ⊥ lx: the wrap).
    let facing = [toward; 3];
    let s = (0.5f32).sqrt();
    let across = [s, -s, 0.0];
    for (light, what) in [
        (disk(1.0), "disk 1 across"),
        (disk(1500.0), "disk 1500 across"),
        (sphere(1.0), "sphere 1 across"),
        (sphere(2000.0), "sphere 2000 across"),
        (quad(1000.0), "quad 1414 by 1225"),
        (quad(100.0), "quad 141 by 122"),
    ] {
        for (n, how) in [(facing, "facing it"), (across, "at the horizon")] {
            let (fixed, want) = shade::<Fx>(&light, &lambert(1.0), x, n, n);
            within(
                fixed,
                want,
                FX_PLAIN.base,
                &format!("fixed point, {what}, {how}"),
            );
            let (single, want) = shade::<f32>(&light, &lambert(1.0), x, n, n);
            within(single, want, F32_PLAIN.base, &format!("f32, {what}, {how}"));
        }
        // The highlight, seen near the mirror direction: its representative point was taken
        // from saturated lengths too (a disk 1 across gave 0.0338 for 0.0097).
        let shiny = specular_only(SpecularParams::Blinn {
            ms: [1.0; 3],
            gamma: 8,
        });
        let n = [0.0, 1.0, 0.0];
        let wr = [0.5, 0.5f32.sqrt(), 0.5];
        let (fixed, want) = shade::<Fx>(&light, &shiny, x, n, wr);
        assert!(want > 1e-3, "{what}: {want}");
        within(
            fixed,
            want,
            FX_PLAIN.base,
            &format!("fixed point, {what}, highlight"),
        );
        let (single, want) = shade::<f32>(&light, &shiny, x, n, wr);
        within(
            single,
            want,
            F32_PLAIN.base,
            &format!("f32, {what}, highlight"),
        );
    }
}

/// A disk seen from far away near its plane was too dim or too bright in fixed point (a
/// whole-domain case: 0.4% off at 760 units; here, under a normal along the axis, black for
/// 0.087 at 700, 10 below the plane, and 0.315 for 0.103 at 300, 2 below): the parallel form factor `1 − 2b²/(1 + q)`
/// cancelled as `b` (the distance from the axis over `h`) neared 1, and `b` itself came from
/// `1/h` rounded to Q12.20. It is now `2 (a² + r²) − 4r²b²/(1 + q)` over `1 + q`, from
/// `a² + b² + r² = 1`, with `b` from each component times `1/h`.
#[test]
fn a_far_disk_seen_near_its_plane_keeps_the_bound() {
    let light = LightParams::Disk {
        center: [0.0; 3],
        facing: [0.0, -1.0, 0.0],
        radius: 1.0,
        color: [50.0; 3],
        g: 2047.0,
    };
    for (d, height) in [
        (700.0f32, 10.0f32),
        (1500.0, 30.0),
        (300.0, 2.0),
        (1000.0, 100.0),
    ] {
        let x = [d, -height, 0.0];
        // Facing the disk's centre, and facing straight up at the disk's plane.
        let len = (d * d + height * height).sqrt();
        let toward = [-d / len, height / len, 0.0];
        for n in [toward, [0.0, 1.0, 0.0], [-0.6, 0.8, 0.0]] {
            let (fixed, want) = shade::<Fx>(&light, &lambert(1.0), x, n, n);
            assert!(want > 0.01, "{d}, {height}: {want}");
            within(
                fixed,
                want,
                FX_PLAIN.base,
                &format!("fixed point at {d}, {height} below the plane, n {n:?}"),
            );
            let (single, want) = shade::<f32>(&light, &lambert(1.0), x, n, n);
            within(
                single,
                want,
                F32_PLAIN.base,
                &format!("f32 at {d}, {height} below the plane, n {n:?}"),
            );
        }
    }
}

/// A hemisphere ambient light's two colours were multiplied by `ma` (and `Le` added) once per
/// material, and in fixed point saturated at 2048 before the blend by the normal: a sky of 2047
/// over `ma = 2` gave 1024 at a normal across `up`, not 2047, and a ground of 1000 under a sky
/// of 1500 over `ma = 1.9` gave 1915 near the ground (143° from `up`), not 1995. The products
/// now saturate only after the blend, along both paths; f32 keeps its bound.
#[test]
fn a_hemisphere_ambient_beyond_the_range_is_not_clipped_before_the_blend() {
    use lightcore_host_tests::domain::ShadeCase;
    use lightcore_host_tests::measure::{FX_TOP, Path, shade_by};
    use lightcore_host_tests::params::HemisphereParams;
    for (sky, ground, ma, le) in [
        (2047.0f32, 0.0f32, 2.0f32, 0.0f32),
        (1500.0, 1000.0, 1.9, 0.0),
        (100.0, 3.0, 30.0, 1.5),
        (0.5, 0.25, 0.5, 0.125),
    ] {
        for degrees in [0.0f32, 60.0, 90.0, 120.0, 143.13, 180.0] {
            let (s, c) = degrees.to_radians().sin_cos();
            let n = [s, c, 0.0];
            let case = ShadeCase {
                lights: Vec::new(),
                ambient_light: [0.0; 3],
                hemisphere: Some(HemisphereParams {
                    sky: [sky; 3],
                    ground: [ground; 3],
                    up: [0.0, 1.0, 0.0],
                }),
                material: MaterialParams {
                    ambient: [ma; 3],
                    emission: [le; 3],
                    ..lambert(0.5)
                },
                position: [0.0; 3],
                normal: n,
                view: n,
            };
            let what = format!("sky {sky}, ground {ground}, ma {ma}, Le {le} at {degrees}°");
            for path in [Path::LightSet, Path::Shader] {
                let (fixed, want) = shade_by::<Fx>(&case, path);
                let got = fixed.r.to_f64();
                within(
                    got,
                    want[0].min(FX_TOP),
                    FX_PLAIN.base,
                    &format!("fixed point, {what}"),
                );
                let (single, want) = shade_by::<f32>(&case, path);
                within(
                    single.r.to_f64(),
                    want[0],
                    F32_PLAIN.base,
                    &format!("f32, {what}"),
                );
            }
        }
    }
}

/// Shade a light over a Lambert material (md = 1) from `x = 0` with `n` up, in both backends:
/// `(fixed point, f32, f64)`, red channel.
fn lit_from_below(light: &LightParams) -> (f64, f64, f64) {
    let (n, wr) = ([0.0, 1.0, 0.0], [0.866_025_4, 0.5, 0.0]);
    let (fixed, want) = shade::<Fx>(light, &lambert(1.0), [0.0; 3], n, wr);
    let (single, _) = shade::<f32>(light, &lambert(1.0), [0.0; 3], n, wr);
    (fixed, single, want)
}

/// A point nearer a disk light's centre than the backend's smallest distance (2^-11 in fixed
/// point, 2^-20 in f32) received nothing, as a point at a point light does, although it sees
/// the disk as well as any (`h = sqrt(d² + R²) ≥ R`): 0.0002 under a disk of radius 1 it
/// was 0 in fixed point for 1.0, and so under the smallest disk at 0.3 R and 0.6 R. Its `d`
/// is now the offset's length.
#[test]
fn a_point_at_a_disk_lights_centre_sees_the_disk() {
    let disk = |r: f32, h: f32| LightParams::Disk {
        center: [0.0, h, 0.0],
        facing: [0.0, -1.0, 0.0],
        radius: r,
        color: [1.0; 3],
        g: r,
    };
    let smallest = 1.0 / 2048.0;
    for (r, h) in [
        (1.0f32, 0.0002f32),
        (smallest, 0.3 * smallest),
        (smallest, 0.6 * smallest),
    ] {
        let (fixed, single, want) = lit_from_below(&disk(r, h));
        let what = format!("R {r}, {h} under its centre");
        within(fixed, want, FX_PLAIN.base, &format!("fixed point: {what}"));
        within(single, want, F32_PLAIN.base, &format!("f32: {what}"));
    }
    // Below f32's smallest distance: 2^-23 under the smallest disk.
    let (_, single, want) = lit_from_below(&disk(smallest, 1.0 / 8_388_608.0));
    within(
        single,
        want,
        F32_PLAIN.base,
        "f32: 2^-23 under the smallest disk",
    );
}

/// A small quad light seen from near it was black in fixed point: its corners, less than
/// 2^-11 from the point, had no direction (the smallest quad, 2^-11 square, 0.3 of its edge
/// away: 0 for 2.43). Its frame is now magnified 1024 times where every corner is within
/// 2^-9 of the point (only directions and ratios of lengths are taken from it).
#[test]
fn a_small_quad_light_seen_from_near_it_is_not_black() {
    let smallest = 1.0 / 2048.0;
    for e in [smallest, 3.0 * smallest] {
        for h in [0.3f32, 1.35] {
            let quad = LightParams::Quad {
                center: [0.0, h * e, 0.0],
                u: [e, 0.0, 0.0],
                v: [0.0, 0.0, e],
                color: [1.0; 3],
                g: e,
            };
            let (fixed, single, want) = lit_from_below(&quad);
            let what = format!("edge {e}, {h} of it away");
            within(fixed, want, FX_PLAIN.base, &format!("fixed point: {what}"));
            within(single, want, F32_PLAIN.base, &format!("f32: {what}"));
        }
    }
}

/// A small disk light seen from near it lost its highlight in fixed point: the direction
/// toward the disk's point nearest the mirror ray came from that point's offset, which for a
/// small disk seen from near is shorter than the backend's smallest distance (2^-11) and had
/// none (the differential test's case: the smallest disk, 1.5 R away and 0.8 R under its
/// plane: 0 for 143 228 in f64). The representative point is now found from the offset and
/// radius doubled until the offset reaches 1/4 on some axis (a direction is the same at any
/// scale).
#[test]
fn a_small_disk_light_seen_from_near_it_keeps_its_highlight() {
    let smallest = 1.0 / 2048.0;
    let (n, wr) = ([0.0, 1.0, 0.0], [-0.866_025_4, 0.5, 0.0]); // the mirror ray 60° off the axis
    for spec in PHONG_AND_BLINN {
        for (r, side, height) in [
            (smallest, 1.3, 0.8),
            (smallest, 1.1, 0.3),
            (1.5 * smallest, 1.2, 0.5),
        ] {
            let light = LightParams::Disk {
                center: [-side * r, height * r, 0.0],
                facing: [0.0, -1.0, 0.0],
                radius: r,
                color: [1.0; 3],
                g: r,
            };
            let m = MaterialParams {
                diffuse: None,
                specular: spec,
                emission: [0.0; 3],
                ambient: [0.0; 3],
            };
            let (fixed, want) = shade::<Fx>(&light, &m, [0.0; 3], n, wr);
            let (single, _) = shade::<f32>(&light, &m, [0.0; 3], n, wr);
            let what = format!("R {r}, {side} R aside, {height} R under, {spec:?}");
            within(fixed, want, FX_PLAIN.base, &format!("fixed point: {what}"));
            within(single, want, F32_PLAIN.base, &format!("f32: {what}"));
        }
    }
}

/// A point within 10^-3 of a large disk light's centre got its highlight 7 times too bright
/// in fixed point (differential-report's case: radius 20.7, 2^-10 from the centre and 2.6e-4
/// from the plane, a Phong lobe of 4e-4 toward the representative point, magnified by a
/// strength of 5700 and `ms` 2047: 697 for 98.9). The direction toward that point kept about
/// ten bits, from an offset of a thousand units of 2^-20; it is now found from the offset
/// doubled until it reaches 1/4 on some axis (10 × 2^-10 away, 11 times the bound before, and
/// still 7 times with the offset magnified only below 2^-9).
#[test]
fn a_point_near_a_large_disk_lights_centre_keeps_its_highlight() {
    let center = [1023.99963f32, 999.5915, -299.566];
    let from_center = [0.00037f32, -0.0009, -0.00025];
    for k in [1.0f32, 3.0, 10.0] {
        let case = one_light(
            LightParams::Disk {
                center,
                facing: [0.731_835_4, -0.169_919_97, 0.659_957_9],
                radius: 20.741_354,
                color: [0.040_824_89; 3],
                g: 1571.1113,
            },
            specular_only(SpecularParams::Phong {
                ms: [2047.0; 3],
                gamma: 1,
            }),
            [
                [0, 1, 2].map(|i| center[i] + k * from_center[i]),
                [-0.135_160_45, -0.695_516_6, 0.705_682_75],
                [-0.631_187_4, -0.680_530_55, -0.372_129_44],
            ],
        );
        keeps_the_contract(&case, &format!("{k} × 2^-10 from the centre"), true);
    }
}

/// A point within a few 10^-3 of a thin quad light's middle got a wrong highlight in fixed
/// point, the direction toward its representative point kept few bits of a short offset:
/// differential-report's cases (a quad 0.9 by 5e-4 seen from 5e-4: 2.32 for 0.674; 2e-3
/// from a sliver 0.02 by 1900: 11.6 for 11.1; a quad 180 by 0.02 seen from 7e-4: 0 for
/// 0.009). It is now found from the offset and half extents doubled until the offset reaches
/// 1/4 on some axis, as the disk's.
#[test]
fn a_point_near_a_thin_quad_lights_middle_keeps_its_highlight() {
    use lightcore_host_tests::domain::ShadeCase;
    let case = |light: LightParams, diffuse, specular, (position, normal, view)| ShadeCase {
        lights: vec![light],
        ambient_light: [0.0; 3],
        hemisphere: None,
        material: MaterialParams {
            diffuse,
            specular,
            emission: [0.0; 3],
            ambient: [0.0; 3],
        },
        position,
        normal,
        view,
    };
    let cases = [
        case(
            LightParams::Quad {
                center: [-221.943_73, 0.001_002_311_7, 0.733_915_3],
                u: [0.891_372_7, -0.161_061_29, 0.265_126_23],
                v: [0.000_149_726_87, 6.866_455e-5, -0.000_460_624_7],
                color: [0.000_130_653_38, 1.585_166_9, 1.907_348_6e-6],
                g: 0.043_125_153,
            },
            Some([1.907_348_6e-6; 3]),
            SpecularParams::Blinn {
                ms: [65.283_43, 0.295_422_55, 15.220_852],
                gamma: 1,
            },
            (
                [-221.943_44, 0.001_345_634_5, 0.734_221_46],
                [-0.116_120_34, 0.966_296_2, 0.229_754_45],
                [-0.090_696_335, 0.989_122_4, 0.115_805_626],
            ),
        ),
        case(
            LightParams::Quad {
                center: [-977.549, 0.095_218_66, 626.3465],
                u: [0.008_163_452, -0.013_195_038, -0.016_414_642],
                v: [-1574.3939, -1018.3233, 35.636_356],
                color: [0.014_195_442, 0.000_764_846_8, 1140.5851],
                g: 17.004_192,
            },
            Some([0.001_402_854_9, 0.0, 0.0]),
            SpecularParams::Blinn {
                ms: [0.005_352_974; 3],
                gamma: 1,
            },
            (
                [-977.549_87, 0.096_314_43, 626.3474],
                [-0.426_371_57, 0.550_048_8, -0.718_090_06],
                [0.700_451_85, 0.047_447_205, -0.712_121],
            ),
        ),
        case(
            LightParams::Quad {
                center: [-0.037_898_064, -414.8952, 15.406_964],
                u: [-180.393_77, -48.422_016, -5.561_319_4],
                v: [-3.719_33e-5, 0.002_360_344, -0.019_351_96],
                color: [0.249_071_12, 1.730_965_6, 78.385_84],
                g: 2.899_23,
            },
            None,
            SpecularParams::Phong {
                ms: [9.536_743e-6, 0.002_377_51, 9.536_743e-6],
                gamma: 1,
            },
            (
                [-0.038_537_025, -414.8954, 15.406_898],
                [-0.513_969_4, 0.498_281_48, -0.698_248_86],
                [0.082_448_006, -0.199_022_3, 0.976_520_54],
            ),
        ),
    ];
    for (i, case) in cases.iter().enumerate() {
        keeps_the_contract(case, &format!("case {i}"), true);
    }
}

/// A small disk light seen from near it was off by up to 176 times the bound in fixed point
/// (differential-report's worst Lambert disk, the smallest 1.1 R away and 0.8 R from its
/// plane: 1134 for 1122, 5.5 times; here 1.0625 R aside and 0.0625 R under its rim: 176
/// times), as its height and distance over `h` kept few bits of offsets of a few hundred
/// units of 2^-20. Its offset and radius are now doubled (exactly) while both are below 1/4,
/// and `d/R` and `g/h` taken from the doubled pair.
#[test]
fn a_small_disk_light_seen_from_near_it_keeps_the_bound() {
    use lightcore_host_tests::domain::ShadeCase;
    let smallest = 1.0f32 / 2048.0;
    let mut cases = vec![ShadeCase {
        lights: vec![LightParams::Disk {
            center: [112.288_025, -0.045_372_01, -188.632_92],
            facing: [-0.092_737_2, -0.494_488_72, -0.864_222_5],
            radius: 0.000_488_769_55,
            color: [0.179_766_65; 3],
            g: 0.001_704_216,
        }],
        ambient_light: [0.0; 3],
        hemisphere: None,
        material: MaterialParams {
            diffuse: Some([1522.2906, 9.536_743e-7, 0.010_936_737]),
            specular: SpecularParams::None,
            emission: [0.0; 3],
            ambient: [0.0; 3],
        },
        position: [112.287_93, -0.045_875_55, -188.633_15],
        normal: [-0.447_306_63, 0.853_104_6, 0.268_569],
        view: [0.101_615_906, 0.034_168_243, -0.994_236_95],
    }];
    // The smallest disk facing down, seen from beside and under its rim, tilted normals (on
    // the 2^-20 grid, so that both backends hold the same parameters).
    for (aside, under) in [
        (1.25f32, 0.3125f32),
        (0.875, 0.125),
        (2.0, 0.5),
        (1.0625, 0.0625),
    ] {
        for n in [[0.0f32, 1.0, 0.0], [0.6, 0.8, 0.0], [-0.6, 0.8, 0.0]] {
            cases.push(ShadeCase {
                lights: vec![LightParams::Disk {
                    center: [aside * smallest, under * smallest, 0.0],
                    facing: [0.0, -1.0, 0.0],
                    radius: smallest,
                    color: [1.0; 3],
                    g: 4.0 * smallest,
                }],
                position: [0.0; 3],
                normal: n,
                view: [0.0, 1.0, 0.0],
                material: MaterialParams {
                    diffuse: Some([1.0; 3]),
                    ..cases[0].material
                },
                ..cases[0].clone()
            });
        }
    }
    // The last geometry, 1.0625 R aside and 0.0625 R under the rim, is where `1 − 4r²b²` and
    // `1 + q − 2b²` cancelled to a few hundredths: f32 missed its bound there by 3.2 and 2.8
    // times at two of its normals, before both came from forms without the cancellation.
    for (i, case) in cases.iter().enumerate() {
        keeps_the_contract(case, &format!("case {i}"), true);
    }
}

/// A point a few units of 2^-20 behind a disk's or a quad's plane was lit in fixed point: the
/// test of the side took `(c − x) . f` from three products each rounded down, whose sum can be
/// up to three units below the exact one, so a point just behind came out in front, and with
/// the light's `(g/h)²` of a near point it got the whole light (found by a seeded run of
/// `differential-report --area`: 451 for 0.0016, a point 5e-4 from the centre of a disk 3.5 in
/// radius with `g = 2047`). The side is now the exact sign in fixed point. Every point of a grid of 2^-20
/// steps across the plane, near the centre, keeps the contract in both backends.
#[test]
fn a_point_just_behind_an_area_lights_plane_is_not_lit() {
    use lightcore_host_tests::domain::ShadeCase;
    use lightcore_host_tests::measure::contract_share;
    let center = [-782.499_4f32, 372.225, 771.271_67];
    let facing = [-0.315_117_84f32, -0.718_675_6, 0.619_843_5];
    // Two edges perpendicular to the facing direction, `u × v` along it: a quad in the
    // same plane.
    let u = [0.0f32, 0.653_118_25, 0.757_255_9];
    let v = [-0.949_052_6_f32, 0.238_624_87, -0.205_809_24];
    let disk = LightParams::Disk {
        center,
        facing,
        radius: 3.485_844_6,
        color: [6.675_72e-6; 3],
        g: 2047.0,
    };
    let quad = LightParams::Quad {
        center,
        u: u.map(|c| c * 46.0),
        v: v.map(|c| c * 46.0),
        color: [6.675_72e-6; 3],
        g: 2047.0,
    };
    let material = MaterialParams {
        diffuse: Some([8.392_334e-5, 9.536_743e-7, 2047.0]),
        specular: SpecularParams::Phong {
            ms: [2047.0, 1.907_348_6e-6, 1_542.831_9],
            gamma: 1024,
        },
        emission: [0.001_607_894_9; 3],
        ambient: [0.0; 3],
    };
    let step = 1.0 / 1_048_576.0;
    for light in [disk, quad] {
        let mut worst = (0.0f64, 0.0f64);
        for i in -6..=6 {
            for j in -6..=6 {
                for k in -6..=6 {
                    // The point, moved by whole steps of the grid.
                    let position = [
                        -782.499_1 + i as f32 * step,
                        372.224_6 + j as f32 * step,
                        771.271_36 + k as f32 * step,
                    ];
                    let case = ShadeCase {
                        lights: vec![light],
                        ambient_light: [0.722_701_1, 1.907_348_6e-6, 9.536_743e-7],
                        hemisphere: None,
                        material,
                        position,
                        normal: [-0.484_318_73, -0.734_538_1, -0.475_277_9],
                        view: [0.997_448_9, 0.046_189_31, -0.054_433_823],
                    };
                    let (fixed, got, want) = contract_share::<Fx>(&case);
                    let (single, _, _) = contract_share::<f32>(&case);
                    assert!(
                        fixed <= 1.0,
                        "fixed point at {position:?}: {got:?} for {want:?} ({fixed:.3} of the contract)"
                    );
                    assert!(
                        single <= 1.0,
                        "f32 at {position:?}: {single:.3} of the contract"
                    );
                    worst = (worst.0.max(fixed), worst.1.max(single));
                }
            }
        }
        assert!(worst.0 < 1.0 && worst.1 < 1.0, "{worst:?}");
    }
}

/// The whole-domain contract allowed f32 four roundings of a cosine, and Phong's near its peak
/// takes about five: a cosine light of 2047 under Phong of exponent 326, `ms` 2047, used 4.8
/// with the hardware square root (found by a seeded run of `differential-report` with `std`:
/// 1.05 times that bound). The contract now allows six (`F32_WHOLE_DOMAIN`, as fixed point's does
/// for its squarings); this case keeps it in both backends, with either square root.
#[test]
fn a_phong_highlight_in_f32_keeps_the_whole_domain_bound() {
    use lightcore_host_tests::domain::ShadeCase;
    use lightcore_host_tests::measure::contract_share;
    use lightcore_host_tests::params::HemisphereParams;
    let case = ShadeCase {
        lights: vec![LightParams::Cosine {
            position: [1_017.435_5, 613.958_3, 873.879_2],
            aim: [-0.029_485_703, 0.356_634_14, -0.925_194_74],
            color: [0.0, 434.294_6, 2047.0],
        }],
        ambient_light: [0.0; 3],
        hemisphere: Some(HemisphereParams {
            sky: [0.002_276_420_6, 1.049_041_75e-5, 2047.0],
            ground: [9.536_743e-7, 0.247_253_42, 0.512_038_23],
            up: [0.098_533_63, 0.063_231_47, -0.156_889_92],
        }),
        material: MaterialParams {
            diffuse: None,
            specular: SpecularParams::Phong {
                ms: [0.001_916_885_4, 0.080_051_42, 2047.0],
                gamma: 326,
            },
            emission: [0.0; 3],
            ambient: [0.0; 3],
        },
        position: [1024.0, 642.243_65, 808.726_87],
        normal: [-0.542_099, -0.136_178_97, 0.829_207_4],
        view: [-0.843_077_66, 0.156_208_04, 0.514_605_5],
    };
    let (single, got, want) = contract_share::<f32>(&case);
    assert!(
        single <= 1.0,
        "f32: {got:?} for {want:?}, {single:.3} of the contract"
    );
    let (fixed, got, want) = contract_share::<Fx>(&case);
    assert!(
        fixed <= 1.0,
        "fixed point: {got:?} for {want:?}, {fixed:.3} of the contract"
    );
}
