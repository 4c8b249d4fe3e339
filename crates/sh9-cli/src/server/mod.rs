//! The HTTP server of `sh9 view`: a minimal HTTP/1.1 responder on std::net
//! for loopback only. GET and HEAD of the embedded page files and of the
//! map given on the command line (`/api/probe`), `Connection: close`.
//!
//! What a hostile local client (or a web page trying DNS rebinding) cannot
//! do, and the test in `tests.rs` that shows it:
//! - run the process out of threads: at most [`Limits::max_connections`]
//!   connections are served at once, one thread each; the next ones get a
//!   `503` and are closed (`caps_concurrent_connections`);
//! - hold a connection by sending slowly: the whole request head must
//!   arrive within [`Limits::head_deadline`], else `408`
//!   (`slow_head_gets_408_at_the_deadline`);
//! - send an oversized head: more than [`http::MAX_HEAD`] bytes is a `400`;
//! - reach the server under another name: the `Host` header must be
//!   `127.0.0.1:PORT` or `localhost:PORT` (`421`), and exactly one `Host`
//!   header is allowed (`400`, `several_host_headers_are_refused`);
//! - read outside the site: only the embedded files are served; `..`
//!   segments, encoded or not, are a `400`.

mod http;
mod respond;
#[cfg(test)]
mod tests;

use std::net::{SocketAddr, TcpListener, TcpStream};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Duration;

/// What the server serves: files by URL path, and the optional probe
/// (its file name and bytes).
pub struct Site {
    pub files: &'static [(&'static str, &'static [u8])],
    pub probe: Option<(String, Vec<u8>)>,
    pub limits: Limits,
}

/// The server's bounds on what clients may make it hold.
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    /// Connections served at once (one thread each).
    pub max_connections: usize,
    /// Time for the whole request head (line and headers) to arrive,
    /// however it is split into reads.
    pub head_deadline: Duration,
    /// Time for a response to be written.
    pub write_timeout: Duration,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            // A browser opens 6 connections per host; 32 leaves room for
            // several tabs and reloads, and bounds the threads at 32.
            max_connections: 32,
            // A browser sends its head in one packet; 10 s is generous for
            // a loaded machine and short for a client trickling bytes.
            head_deadline: Duration::from_secs(10),
            // The largest body is the map (up to hundreds of MB on loopback).
            write_timeout: Duration::from_secs(30),
        }
    }
}

/// Decrements the count of open connections when a handler ends, however
/// it ends.
struct Slot(Arc<AtomicUsize>);

impl Drop for Slot {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::SeqCst);
    }
}

/// Takes a connection slot, or `None` when all are in use.
fn take_slot(open: &Arc<AtomicUsize>, max: usize) -> Option<Slot> {
    open.fetch_update(Ordering::SeqCst, Ordering::SeqCst, |n| {
        (n < max).then_some(n + 1)
    })
    .ok()
    .map(|_| Slot(open.clone()))
}

/// Accepts connections until `stop` is set, one thread each, at most
/// `site.limits.max_connections` at once.
pub fn serve(listener: TcpListener, site: Arc<Site>, stop: Arc<AtomicBool>) {
    let addr = listener.local_addr().ok();
    let open = Arc::new(AtomicUsize::new(0));
    for conn in listener.incoming() {
        if stop.load(Ordering::SeqCst) {
            break;
        }
        let Ok(stream) = conn else { continue };
        let Some(slot) = take_slot(&open, site.limits.max_connections) else {
            busy(stream);
            continue;
        };
        let site = site.clone();
        // If no thread can be made, the connection (and its slot) drop.
        let _ = std::thread::Builder::new()
            .name("sh9-view-conn".into())
            .spawn(move || {
                let _slot = slot;
                let _ = handle(stream, &site, addr);
            });
    }
}

/// A `503` written from the accepting thread without reading the request:
/// bounded by a short write timeout, so a client that does not read cannot
/// stall the accept loop.
fn busy(stream: TcpStream) {
    let _ = stream.set_write_timeout(Some(Duration::from_millis(200)));
    let mut r = http::Response::text(503, "Service Unavailable", "too many connections");
    r.extra.push(("Retry-After", "1".into()));
    let _ = http::write_response(&stream, &r, false);
}

fn handle(stream: TcpStream, site: &Site, addr: Option<SocketAddr>) -> std::io::Result<()> {
    stream.set_write_timeout(Some(site.limits.write_timeout))?;
    let (resp, head_only) = match http::read_head(&stream, site.limits.head_deadline) {
        Ok(head) => respond::respond(&head, site, addr),
        Err(http::HeadError::Timeout) => (
            http::Response::text(408, "Request Timeout", "request head not received in time"),
            false,
        ),
        Err(http::HeadError::Bad(msg)) => (http::Response::text(400, "Bad Request", &msg), false),
    };
    http::write_response(&stream, &resp, head_only)?;
    http::linger(&stream);
    Ok(())
}
