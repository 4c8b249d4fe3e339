//! The streaming projection gives the same bits as the whole-image one,
//! whatever the pieces and their order, and refuses pieces that do not fit.

mod common;
use common::*;
use sh9::layout::LayoutKind;
use sh9::projection::{project_detailed, StreamProjector};
use sh9::{Error, ImageView};

/// A smooth map with a sharp feature, so every coefficient is non-trivial.
fn map(kind: LayoutKind, size: usize) -> (sh9::layout::EnvLayout, Vec<f32>) {
    let l = layout(kind, size);
    let data = render(&l, |d| {
        let sun = if d[1] > 0.95 { 40.0 } else { 0.0 };
        [1.0 + d[0] + sun, 0.5 + 0.3 * d[2] * d[1], 0.2 + d[1] * d[1]]
    });
    (l, data)
}

fn streamed(
    l: &sh9::layout::EnvLayout,
    data: &[f32],
    pieces: &[(usize, usize)],
) -> sh9::projection::Projection {
    use sh9::layout::Layout;
    let stride = 3 * l.width();
    // On rayon's pool and on this thread alone: the same bits.
    let [a, b] = [true, false].map(|parallel| {
        let mut s = StreamProjector::new(l.clone()).with_parallel(parallel);
        for &(y0, k) in pieces {
            s.feed(y0, &data[y0 * stride..(y0 + k) * stride]).unwrap();
        }
        assert_eq!(s.missing_rows(), 0);
        s.finish().unwrap()
    });
    assert_eq!(a.coeffs.c, b.coeffs.c, "with_parallel(false)");
    assert_eq!(a.solid_angle_sum, b.solid_angle_sum);
    a
}

/// Pieces of `k` rows covering `0..h`, in order or reversed.
fn pieces(h: usize, k: usize, reversed: bool) -> Vec<(usize, usize)> {
    let mut p: Vec<(usize, usize)> = (0..h).step_by(k).map(|y| (y, k.min(h - y))).collect();
    if reversed {
        p.reverse();
    }
    p
}

#[test]
fn streaming_is_bit_identical_to_the_whole_image() {
    for (kind, size) in [
        (LayoutKind::LatLong, 45),
        (LayoutKind::Angular, 50),
        (LayoutKind::MirrorBall, 33),
        (LayoutKind::VCross, 12),
        (LayoutKind::HCross, 11),
        (LayoutKind::Faces, 8),
    ] {
        let (l, data) = map(kind, size);
        use sh9::layout::Layout;
        let (w, h) = (l.width(), l.height());
        let whole = project_detailed(&ImageView::new(w, h, &data).unwrap(), &l).unwrap();
        for (k, rev) in [
            (h, false),
            (1, true),
            (7, false),
            (7, true),
            (16, true),
            (40, false),
        ] {
            let s = streamed(&l, &data, &pieces(h, k, rev));
            // Bit for bit: the same kernel per row and the same fixed-order
            // reduction over blocks.
            assert_eq!(
                s.coeffs.c,
                whole.coeffs.c,
                "{} pieces {k} rev {rev}",
                kind.name()
            );
            assert_eq!(s.solid_angle_sum, whole.solid_angle_sum);
        }
    }
}

#[test]
fn streaming_refuses_pieces_that_do_not_fit() {
    use sh9::layout::Layout;
    let (l, data) = map(LayoutKind::LatLong, 20);
    let stride = 3 * l.width();
    let mut s = StreamProjector::new(l.clone());
    s.feed(0, &data[..5 * stride]).unwrap();
    let twice = s.feed(3, &data[3 * stride..4 * stride]).unwrap_err();
    assert!(
        matches!(
            twice,
            Error::StreamRows {
                what: "rows fed twice",
                ..
            }
        ),
        "{twice}"
    );
    let past = s.feed(19, &data[..2 * stride]).unwrap_err();
    assert!(
        matches!(
            past,
            Error::StreamRows {
                what: "past the last row",
                ..
            }
        ),
        "{past}"
    );
    let ragged = s.feed(6, &data[..stride + 1]).unwrap_err();
    assert!(
        matches!(
            ragged,
            Error::StreamRows {
                what: "not whole rows",
                ..
            }
        ),
        "{ragged}"
    );
    assert_eq!(s.missing_rows(), 15);
    let missing = s.finish().unwrap_err();
    assert!(
        matches!(
            missing,
            Error::StreamRows {
                first: 0,
                rows: 15,
                ..
            }
        ),
        "{missing}"
    );
    assert!(missing.to_string().contains("never fed"), "{missing}");
}
