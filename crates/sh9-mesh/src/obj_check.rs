//! Face indices of an OBJ file checked before tobj sees them. tobj 4.0
//! turns a relative index (`f -11`) into `count - 11` cast to usize, so an
//! index reaching before the first element wraps to about 2^64, and
//! `vt * 2 + 1` and `vn * 3 + 2` then overflow: a panic (found by the
//! mutation run, `obj_relative_index_before_the_first_normal_is_an_error`).
//! A positive index above 2^62 overflows the same way. So every numeric
//! index of an `f`, `l` or `p` line must name an element already defined:
//! `1..=count`, or `-count..=-1` counted back from the last one (the OBJ
//! specification's relative indices). Index 0 and non-numbers are left to
//! tobj, which refuses or ignores them safely.

/// The first out-of-range index, worded for "{file}: {problem}".
pub(crate) fn check_indices(bytes: &[u8]) -> Result<(), String> {
    // Elements defined so far: positions, texture coordinates, normals.
    let mut counts = [0i128; 3];
    for (n, line) in bytes.split(|&b| b == b'\n').enumerate() {
        let Ok(line) = std::str::from_utf8(line) else {
            continue; // tobj refuses a file that is not UTF-8
        };
        let mut tokens = line.split_whitespace();
        match tokens.next() {
            Some("v") => counts[0] += 1,
            Some("vt") => counts[1] += 1,
            Some("vn") => counts[2] += 1,
            Some("f" | "l" | "p") => {
                for t in tokens {
                    check_vertex(t, &counts, n + 1)?;
                }
            }
            _ => {}
        }
    }
    Ok(())
}

/// One `v/vt/vn` reference of a face on line `line`.
fn check_vertex(token: &str, counts: &[i128; 3], line: usize) -> Result<(), String> {
    const WHAT: [&str; 3] = ["vertex", "texture coordinate", "normal"];
    for (k, part) in token.split('/').enumerate().take(3) {
        let Ok(i) = part.parse::<i128>() else {
            continue;
        };
        let count = counts[k];
        let ok = i == 0 || (1..=count).contains(&i) || (-count..=-1).contains(&i);
        if !ok {
            return Err(format!(
                "line {line}: {} index {i} out of range ({count} defined before it)",
                WHAT[k]
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::check_indices;

    #[test]
    fn accepts_absolute_and_relative_indices_in_range() {
        let ok = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/-1/1 -1//-1\n";
        assert_eq!(check_indices(ok.as_bytes()), Ok(()));
    }

    #[test]
    fn refuses_indices_before_the_first_or_after_the_last() {
        let e = check_indices(b"v 0 0 0\nvn 0 0 1\nf 1//-11 1 1\n").unwrap_err();
        assert_eq!(
            e,
            "line 3: normal index -11 out of range (1 defined before it)"
        );
        let e = check_indices(b"v 0 0 0\nvt 0 0\nf 1/4611686018427387904 1 1\n").unwrap_err();
        assert!(
            e.contains("texture coordinate index 4611686018427387904"),
            "{e}"
        );
        // Defined after the face does not count.
        assert!(check_indices(b"f 1 1 1\nv 0 0 0\n").is_err());
    }
}
