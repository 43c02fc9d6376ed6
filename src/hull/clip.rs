//! Exact clipping of a flat triangular panel against a surface given by a signed value at its
//! corners (depth below the free surface: positive wet). The cut points are where the value
//! interpolated linearly along each edge is zero, so for a plane (still water, or the plane a
//! heeled ship sees) the cut is exact, and for a wave it is the chordal approximation of the
//! waterline on that panel. The wetted piece moves continuously with the pose: no panel is
//! switched on or off whole. Depends on: nalgebra.

use nalgebra::Vector3;

/// Point on edge a→b where the linearly interpolated value is zero.
#[inline(always)]
fn cut(a: &Vector3<f64>, b: &Vector3<f64>, ha: f64, hb: f64) -> Vector3<f64> {
    let t = ha / (ha - hb);
    a + (b - a) * t
}

/// Call `emit` with the wetted part of triangle `p` (corners counter-clockwise from outside)
/// as zero, one or two triangles with the same orientation. `h` is the depth of each corner
/// below the free surface (m): `h > 0` is wet; a corner exactly on the surface counts as dry
/// (the piece it would add has zero area).
#[inline]
pub fn clip_triangle(p: &[Vector3<f64>; 3], h: [f64; 3], mut emit: impl FnMut(&[Vector3<f64>; 3])) {
    let wet = [h[0] > 0.0, h[1] > 0.0, h[2] > 0.0];
    let n = wet.iter().filter(|&&w| w).count();
    match n {
        0 => {}
        3 => emit(p),
        1 => {
            let i = wet.iter().position(|&w| w).unwrap();
            let (j, k) = ((i + 1) % 3, (i + 2) % 3);
            emit(&[
                p[i],
                cut(&p[i], &p[j], h[i], h[j]),
                cut(&p[i], &p[k], h[i], h[k]),
            ]);
        }
        _ => {
            let i = wet.iter().position(|&w| !w).unwrap();
            let (j, k) = ((i + 1) % 3, (i + 2) % 3);
            let cij = cut(&p[j], &p[i], h[j], h[i]);
            let cki = cut(&p[k], &p[i], h[k], h[i]);
            emit(&[cij, p[j], p[k]]);
            emit(&[cij, p[k], cki]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(t: &[Vector3<f64>; 3]) -> Vector3<f64> {
        (t[1] - t[0]).cross(&(t[2] - t[0])) * 0.5
    }

    #[test]
    fn pieces_keep_orientation_and_partition_the_area() {
        let p = [
            Vector3::new(0.0, 0.0, 0.0),
            Vector3::new(2.0, 0.0, 0.0),
            Vector3::new(0.0, 2.0, 0.0),
        ];
        let whole = area(&p);
        for h in [[1.0, -1.0, -1.0], [1.0, 1.0, -3.0], [-0.5, 2.0, 1.0]] {
            let mut wet = Vector3::zeros();
            clip_triangle(&p, h, |t| wet += area(t));
            let mut dry = Vector3::zeros();
            clip_triangle(&p, [-h[0], -h[1], -h[2]], |t| dry += area(t));
            assert!((wet + dry - whole).norm() < 1e-14, "{h:?}");
            assert!(wet.z > 0.0 && dry.z > 0.0);
        }
        // One corner wet with h = (1, -1, -1): the cut is at the edge midpoints, area 1/4.
        let mut a = 0.0;
        clip_triangle(&p, [1.0, -1.0, -1.0], |t| a += area(t).z);
        assert!((a - 0.5).abs() < 1e-14);
    }
}
