use super::{ceil_whole, floor_whole};

/// The cast-based floor and ceil equal the library's on fractions, whole numbers and their
/// neighbours, around 2^52 and 2^63, and on huge, infinite and NaN input (−0 and +0 compare
/// equal, the one difference).
#[test]
fn whole_floor_and_ceil_equal_the_library_ones() {
    let mut xs = vec![
        0.0,
        -0.0,
        1e300,
        -1e300,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::MAX,
        f64::MIN,
    ];
    for k in -40..=40 {
        let x = k as f64 * 0.25;
        xs.extend([x, x.next_up(), x.next_down()]);
    }
    for big in [2f64.powi(52), 2f64.powi(53), 2f64.powi(63), 2f64.powi(64)] {
        for x in [big, -big] {
            xs.extend([x, x.next_up(), x.next_down(), x + 0.5, x - 0.5]);
        }
    }
    for x in xs {
        assert_eq!(floor_whole(x), x.floor(), "floor {x:e}");
        assert_eq!(ceil_whole(x), x.ceil(), "ceil {x:e}");
    }
    assert!(floor_whole(f64::NAN).is_nan() && ceil_whole(f64::NAN).is_nan());
}
