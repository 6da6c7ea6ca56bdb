//! Shades the golden cases in fixed point and f32 and compares with the golden fixture: fixed
//! point bit for bit, f32 within its bound of the f64 reference (and, for information only,
//! how many f32 results have the bits x86_64 gave). Exits 0 when every case passes.
#![no_std]
#![no_main]

use lightcore_firmware::{check, exercise, print, print_u32, CASES};

fn run() -> bool {
    let (mut fixed_ok, mut f32_ok, mut f32_same) = (0u32, 0u32, 0u32);
    let mut checksum = 0u32;
    for (i, case) in CASES.iter().enumerate() {
        let o = check(case);
        fixed_ok += o.fixed_exact as u32;
        f32_ok += o.f32_within as u32;
        f32_same += o.f32_same_bits as u32;
        if !o.fixed_exact || !o.f32_within {
            print(b"case ");
            print_u32(i as u32);
            print(if o.fixed_exact {
                b": f32 outside its bound\n"
            } else {
                b": fixed point differs from the golden fixture\n"
            });
        }
        checksum = checksum.wrapping_add(exercise::<lightcore::Fx>(case));
        checksum = checksum.wrapping_add(exercise::<f32>(case));
    }
    #[cfg(feature = "deliberate-panic")]
    {
        // A reachable panic: indexing past the end with an index the compiler cannot know.
        let i = unsafe { core::ptr::read_volatile(&checksum) } as usize;
        checksum = checksum.wrapping_add(CASES[i + CASES.len()].fixed[0] as u32);
    }
    let total = CASES.len() as u32;
    print(b"golden cases: ");
    print_u32(total);
    print(b", fixed point bit-identical to the golden fixture: ");
    print_u32(fixed_ok);
    print(b", f32 within bound: ");
    print_u32(f32_ok);
    print(b", f32 bit-identical to x86_64: ");
    print_u32(f32_same);
    print(b" (checksum ");
    print_u32(checksum);
    print(b")\n");
    let ok = fixed_ok == total && f32_ok == total;
    print(if ok {
        b"golden: PASS\n"
    } else {
        b"golden: FAIL\n"
    });
    ok
}

lightcore_firmware::firmware_main!(run);
