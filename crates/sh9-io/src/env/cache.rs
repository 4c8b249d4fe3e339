//! Layouts by (kind, width, height), built once per process: a batch of
//! thousands of same-size maps pays for the disc layouts' exact solid angles
//! (8-12 ms for a 1000x1000 angular probe on 2 loaded cores) only once.
//! Clones share the tables. Used by every front end (the CLI, Python's
//! single and batch calls, the viewer).

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

use sh9::layout::{EnvLayout, LayoutKind};

type Cache = Mutex<HashMap<(LayoutKind, usize, usize), EnvLayout>>;

/// Bounded: a folder of mixed sizes must not grow the cache without limit.
const MAX_ENTRIES: usize = 16;

/// The layout of `kind` for a `w x h` image, from the cache when built
/// before; `Err` is the core's error for a size that does not fit.
pub fn layout(kind: LayoutKind, w: usize, h: usize) -> Result<EnvLayout, sh9::Error> {
    static CACHE: OnceLock<Cache> = OnceLock::new();
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    if let Some(l) = cache
        .lock()
        .ok()
        .and_then(|c| c.get(&(kind, w, h)).cloned())
    {
        return Ok(l);
    }
    let l = EnvLayout::new(kind, w, h)?;
    if let Ok(mut c) = cache.lock() {
        if c.len() >= MAX_ENTRIES {
            c.clear();
        }
        c.insert((kind, w, h), l.clone());
    }
    Ok(l)
}
