//! Mutation runs over the decoders (sh9-io) and the mesh loaders, through
//! the projects' own load functions, on the stable toolchain, plus a replay
//! of the committed fuzz corpus (fuzz/corpus/TARGET).
//!
//! In the test suite each run is small (a few seconds in debug); the full
//! run of issue 10 (10,000 decoder inputs, 1,000 mesh inputs) is
//! `bash scripts/fuzz.sh --mutate`, which sets `SH9_MUTATE_DECODERS` and
//! `SH9_MUTATE_MESHES` and prints the counts. Every input must come back
//! as a value or as an error of one line, never a panic; a mesh input must
//! finish (no FIFO or endless read is possible from bytes).

use sh9_mesh::gltf::load_gltf_bytes_with;
use sh9_mesh::obj::load_obj_bytes_with;
use sh9_mesh::MeshLimits;
use std::cell::Cell;
use std::path::{Path, PathBuf};
use std::sync::Once;

thread_local! {
    /// Panics on this thread, caught or not: a loader that catches a panic
    /// of a dependency still prints its message to the user.
    static PANICS: Cell<usize> = const { Cell::new(0) };
}

/// Counts every panic in [`PANICS`] (then prints it as usual).
fn count_panics() {
    static HOOK: Once = Once::new();
    HOOK.call_once(|| {
        let default = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            PANICS.with(|p| p.set(p.get() + 1));
            default(info);
        }));
    });
}

/// Tiny deterministic PRNG (xorshift64*), so failures reproduce.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// Values that hit size checks: zero, one, sign and width boundaries.
const INTERESTING: [u32; 9] = [
    0,
    1,
    0x7f,
    0xff,
    0xffff,
    0x0100_0000,
    0x7fff_ffff,
    0x8000_0000,
    0xffff_ffff,
];

/// One mutant of `seed`: one to four of bit flips, interesting 32-bit
/// values, truncation, a duplicated chunk, inserted digits (text formats).
fn mutate(seed: &[u8], rng: &mut Rng) -> Vec<u8> {
    let mut b = seed.to_vec();
    for _ in 0..1 + rng.below(4) {
        if b.is_empty() {
            b.push(rng.next() as u8);
        }
        let i = rng.below(b.len());
        match rng.below(6) {
            0 => b[i] ^= 1 << rng.below(8),
            1 => {
                let v = INTERESTING[rng.below(INTERESTING.len())].to_le_bytes();
                for (k, x) in v.iter().enumerate() {
                    if let Some(slot) = b.get_mut(i + k) {
                        *slot = *x;
                    }
                }
            }
            2 => b.truncate(i),
            3 => {
                let end = (i + 1 + rng.below(64)).min(b.len());
                let chunk = b[i..end].to_vec();
                let at = rng.below(b.len());
                b.splice(at..at, chunk);
            }
            4 => {
                let digits = ["9", "99999999999", "-1", "1e38", "nan", "0"];
                let d = digits[rng.below(digits.len())].as_bytes();
                b.splice(i..i, d.iter().copied());
            }
            _ => b[i] = [0, 0x7f, 0x80, 0xff, b' ', b'\n'][rng.below(6)],
        }
    }
    b
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The committed seeds of one fuzz target, with their file names.
fn named_corpus(target: &str) -> Vec<(String, Vec<u8>)> {
    let dir = repo().join("fuzz/corpus").join(target);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no seeds in {}", dir.display());
    files
        .iter()
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read(p).unwrap())
        })
        .collect()
}

/// The seeds' bytes only.
fn corpus(target: &str) -> Vec<Vec<u8>> {
    named_corpus(target).into_iter().map(|(_, b)| b).collect()
}

/// Whether a seed is one the loader must refuse: a hostile case of
/// docs/robustness.md or a fuzz finding (`hostile_*`), or a file whose
/// references cannot be read from bytes (`refused_*`).
fn must_be_refused(name: &str) -> bool {
    name.starts_with("hostile_") || name.starts_with("refused_")
}

fn count(var: &str, default: usize) -> usize {
    std::env::var(var)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// Loads `bytes` as `target` through its load function; `Err` is the
/// message, which must be one line.
fn load(target: &str, bytes: &[u8]) -> Result<(), String> {
    let limits = MeshLimits::default();
    let name = format!("mutant.{target}");
    let r = match target {
        "obj" => load_obj_bytes_with(bytes, None, &name, &limits)
            .map(|_| ())
            .map_err(|e| e.to_string()),
        "gltf" | "glb" => load_gltf_bytes_with(bytes, None, &name, &limits)
            .map(|_| ())
            .map_err(|e| e.to_string()),
        _ => sh9_io::load_bytes(bytes, &name)
            .map(|_| ())
            .map_err(|e| e.to_string()),
    };
    if let Err(msg) = &r {
        assert!(!msg.contains('\n'), "{target}: not one line: {msg:?}");
        assert!(
            msg.contains(&name) || msg.starts_with("nothing to render"),
            "{target}: does not name the file: {msg}"
        );
    }
    r
}

/// `n` mutants spread over the targets' seeds; returns (inputs, errors).
fn run(targets: &[&str], n: usize, seed: u64) -> (usize, usize) {
    let mut rng = Rng(seed);
    let seeds: Vec<(&str, Vec<u8>)> = targets
        .iter()
        .flat_map(|t| corpus(t).into_iter().map(move |s| (*t, s)))
        .collect();
    count_panics();
    let mut errors = 0;
    for i in 0..n {
        let (target, s) = &seeds[i % seeds.len()];
        let m = mutate(s, &mut rng);
        let before = PANICS.with(Cell::get);
        let r = std::panic::catch_unwind(|| load(target, &m));
        let caught = PANICS.with(Cell::get) > before;
        match r {
            Ok(Ok(())) if !caught => {}
            Ok(Err(_)) if !caught => errors += 1,
            _ => {
                let path = std::env::temp_dir().join(format!("sh9-mutant-{i}.{target}"));
                std::fs::write(&path, &m).unwrap();
                panic!(
                    "{target} mutant {i} panicked (caught or not); saved as {}",
                    path.display()
                );
            }
        }
    }
    (n, errors)
}

#[test]
fn replays_the_fuzz_corpus() {
    // A valid seed loads; a hostile one (or a past finding) is refused with
    // one line naming the file (`load` checks the message), never a panic.
    count_panics();
    for t in ["hdr", "exr", "pfm", "png", "obj", "gltf", "glb"] {
        for (name, s) in named_corpus(t) {
            let before = PANICS.with(Cell::get);
            let r = load(t, &s);
            assert_eq!(PANICS.with(Cell::get), before, "{t} seed {name} panicked");
            if must_be_refused(&name) {
                assert!(r.is_err(), "{t} seed {name} loaded but must be refused");
            } else {
                r.unwrap_or_else(|e| panic!("{t} seed {name}: {e}"));
            }
        }
    }
}

#[test]
fn mutated_decoder_inputs_never_panic() {
    // 400 in the suite (about a second in debug); 10,000 in the full run.
    let n = count("SH9_MUTATE_DECODERS", 400);
    let (inputs, errors) = run(&["hdr", "exr", "pfm", "png"], n, 0x5eed_0001);
    eprintln!("mutate: {inputs} decoder inputs, {errors} refused, 0 panics");
}

#[test]
fn mutated_mesh_inputs_never_panic() {
    // 200 in the suite; 1,000 in the full run.
    let n = count("SH9_MUTATE_MESHES", 200);
    let (inputs, errors) = run(&["obj", "gltf", "glb"], n, 0x5eed_0002);
    eprintln!("mutate: {inputs} mesh inputs, {errors} refused, 0 panics");
}
