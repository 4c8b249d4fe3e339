//! Many inputs, streamed: each worker thread takes the next input, does the
//! whole work of it (decode, project, format) and hands over only the small
//! result, which is written as soon as it and every result before it are
//! done. At most one decoded image per worker is alive at a time, so memory
//! is bounded by the thread count, not by the batch (issue 10, item 7).

use crate::error::Result;
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;

/// Runs `work` on every item on `threads` worker threads (a rayon pool of
/// that size, which the projection inside uses too) and gives the results to
/// `emit` in item order, each as soon as it and those before it are done.
/// An error of `emit` (standard output failed) stops the workers after the
/// item each is on and is returned. A panic in `work` is given to `emit` as
/// `on_panic(index)`, so one bad input never takes the others with it.
/// A single item runs on the caller's thread (no pool of its own).
pub fn ordered_parallel<T: Sync, R: Send>(
    items: &[T],
    threads: usize,
    work: impl Fn(&T) -> R + Sync,
    on_panic: impl Fn(usize) -> R + Sync,
    mut emit: impl FnMut(R) -> Result<()>,
) -> Result<()> {
    if let [item] = items {
        // One input runs on this thread: a pool of one worker would keep
        // the projection's fan-out (a disc layout's tables) off the other
        // cores, and `EnvArgs::load_options` sees a core to spare for the
        // decoder.
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| work(item)))
            .unwrap_or_else(|_| on_panic(0));
        return emit(r);
    }
    let next = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let (tx, rx) = mpsc::channel::<(usize, R)>();
    // The workers are the threads of a pool of their own, so the
    // projection's fan-out inside `work` runs on the worker's thread (or is
    // stolen by an idle worker at the end) instead of being handed to the
    // global pool and waited for, every 64 rows of every map.
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.clamp(1, items.len().max(1)))
        .build()
        .map_err(|e| crate::error::CliError::runtime(e.to_string()))?;
    std::thread::scope(|s| {
        let (next, stop, work, on_panic, pool) = (&next, &stop, &work, &on_panic, &pool);
        s.spawn(move || {
            pool.broadcast(|_| {
                let tx = tx.clone();
                loop {
                    let i = next.fetch_add(1, Ordering::SeqCst);
                    if i >= items.len() || stop.load(Ordering::SeqCst) {
                        break;
                    }
                    let r =
                        std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| work(&items[i])))
                            .unwrap_or_else(|_| on_panic(i));
                    if tx.send((i, r)).is_err() {
                        break;
                    }
                }
            });
            drop(tx);
        });
        // Results that arrived before an earlier one: small (text), and
        // at most `items.len()` of them.
        let mut pending = BTreeMap::new();
        let mut want = 0usize;
        let mut result = Ok(());
        for (i, r) in rx {
            pending.insert(i, r);
            while let Some(r) = pending.remove(&want) {
                want += 1;
                if result.is_ok() {
                    result = emit(r);
                    if result.is_err() {
                        stop.store(true, Ordering::SeqCst);
                    }
                }
            }
        }
        result
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_come_in_item_order_on_any_thread_count() {
        let items: Vec<u64> = (0..50).collect();
        for threads in [1, 2, 7] {
            let mut got = Vec::new();
            ordered_parallel(
                &items,
                threads,
                |&i| {
                    // Later items finish first: the order must come from
                    // the reordering, not from the timing.
                    std::thread::sleep(std::time::Duration::from_micros(50 * (50 - i)));
                    i * i
                },
                |_| u64::MAX,
                |r| {
                    got.push(r);
                    Ok(())
                },
            )
            .unwrap();
            let want: Vec<u64> = items.iter().map(|i| i * i).collect();
            assert_eq!(got, want, "{threads} threads");
        }
    }

    #[test]
    fn a_panicking_item_is_reported_and_the_others_go_on() {
        let items: Vec<u32> = (0..5).collect();
        let mut got = Vec::new();
        let hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        ordered_parallel(
            &items,
            2,
            |&i| {
                assert_ne!(i, 2, "bad item");
                i as i64
            },
            |i| -(i as i64),
            |r| {
                got.push(r);
                Ok(())
            },
        )
        .unwrap();
        std::panic::set_hook(hook);
        assert_eq!(got, vec![0, 1, -2, 3, 4]);
    }

    /// One input runs on the caller's thread (so its projection can use the
    /// global pool), and its panic is still reported, not propagated.
    #[test]
    fn one_item_runs_on_the_callers_thread_and_a_panic_is_reported() {
        let me = std::thread::current().id();
        let mut got = Vec::new();
        ordered_parallel(
            &[7u32],
            2,
            |&i| (i, std::thread::current().id() == me),
            |_| (0, false),
            |r| {
                got.push(r);
                Ok(())
            },
        )
        .unwrap();
        assert_eq!(got, vec![(7, true)]);
        let hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        let mut got = Vec::new();
        ordered_parallel(
            &[1u32],
            2,
            |&i| -> i64 { panic!("bad item {i}") },
            |i| -(i as i64) - 1,
            |r| {
                got.push(r);
                Ok(())
            },
        )
        .unwrap();
        std::panic::set_hook(hook);
        assert_eq!(got, vec![-1]);
    }

    #[test]
    fn an_emit_error_stops_the_batch() {
        let items: Vec<u32> = (0..1000).collect();
        let done = AtomicUsize::new(0);
        let r = ordered_parallel(
            &items,
            2,
            |_| {
                std::thread::sleep(std::time::Duration::from_millis(1));
                done.fetch_add(1, Ordering::SeqCst)
            },
            |_| 0,
            |_| Err(crate::error::CliError::runtime("stdout failed")),
        );
        assert!(r.is_err());
        // Stopped long before the end (each worker finishes its own item).
        assert!(done.load(Ordering::SeqCst) < 1000);
    }
}
