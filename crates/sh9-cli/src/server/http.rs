//! HTTP/1.1 on a `TcpStream`: reading a request head under one deadline,
//! writing a response, closing politely. No routing (see `respond.rs`).

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::time::{Duration, Instant};

/// The largest request head read (request line and headers).
pub const MAX_HEAD: usize = 16 * 1024;

/// A response: status, type, body and extra headers.
pub struct Response {
    pub status: u16,
    pub reason: &'static str,
    pub content_type: &'static str,
    pub body: Vec<u8>,
    pub extra: Vec<(&'static str, String)>,
}

impl Response {
    pub fn text(status: u16, reason: &'static str, msg: &str) -> Response {
        Response {
            status,
            reason,
            content_type: "text/plain; charset=utf-8",
            body: format!("{status} {reason}: {msg}\n").into_bytes(),
            extra: Vec::new(),
        }
    }
}

/// Why no request head was read.
#[derive(Debug, PartialEq)]
pub enum HeadError {
    /// The deadline passed first.
    Timeout,
    /// Malformed, too large, or the client closed early.
    Bad(String),
}

/// Reads from a stream with one deadline for everything: each read waits
/// at most the time left, so a client sending a byte every few seconds
/// still runs out of time (a per-read timeout would wait forever).
struct DeadlineReader<'a> {
    stream: &'a TcpStream,
    deadline: Instant,
}

impl Read for DeadlineReader<'_> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let left = self.deadline.saturating_duration_since(Instant::now());
        if left.is_zero() {
            return Err(std::io::ErrorKind::TimedOut.into());
        }
        self.stream.set_read_timeout(Some(left))?;
        let mut s = self.stream;
        s.read(buf)
    }
}

/// Request line and headers, up to the blank line, all within `deadline`.
pub fn read_head(stream: &TcpStream, deadline: Duration) -> Result<Vec<String>, HeadError> {
    let mut r = BufReader::new(DeadlineReader {
        stream,
        deadline: Instant::now() + deadline,
    });
    read_lines(&mut r)
}

fn read_lines(r: &mut impl BufRead) -> Result<Vec<String>, HeadError> {
    let mut lines = Vec::new();
    let mut total = 0;
    loop {
        let mut line = Vec::new();
        let n = r
            .by_ref()
            .take((MAX_HEAD - total + 1) as u64)
            .read_until(b'\n', &mut line)
            .map_err(|e| match e.kind() {
                std::io::ErrorKind::TimedOut | std::io::ErrorKind::WouldBlock => HeadError::Timeout,
                _ => HeadError::Bad(e.to_string()),
            })?;
        if n == 0 {
            return Err(HeadError::Bad(
                "connection closed before the end of the request head".into(),
            ));
        }
        total += n;
        if total > MAX_HEAD {
            return Err(HeadError::Bad("request head too large".into()));
        }
        let s = String::from_utf8(line)
            .map_err(|_| HeadError::Bad("request head is not UTF-8".into()))?;
        let s = s.trim_end_matches(['\r', '\n']).to_owned();
        if s.is_empty() {
            if lines.is_empty() {
                continue; // tolerate a stray CRLF before the request line
            }
            return Ok(lines);
        }
        lines.push(s);
    }
}

/// The decoded path of a request target, refusing anything that could name
/// a file outside the site: `..` or `.` segments (also percent-encoded),
/// backslashes, NUL, invalid escapes, non-UTF-8, absolute-form URLs.
pub fn clean_path(target: &str) -> Result<String, String> {
    let raw = target.split(['?', '#']).next().unwrap_or("");
    if !raw.starts_with('/') {
        return Err("request target must be a path starting with /".into());
    }
    let bytes = raw.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok());
            match hex {
                Some(b) => out.push(b),
                None => return Err("invalid percent escape in the path".into()),
            }
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    let s = String::from_utf8(out).map_err(|_| "path is not UTF-8".to_string())?;
    if s.contains('\\') || s.contains('\0') {
        return Err("path holds a backslash or NUL".into());
    }
    if s.split('/').any(|seg| seg == ".." || seg == ".") {
        return Err("path leaves the site ('..' or '.' segment)".into());
    }
    Ok(s)
}

pub fn percent_encode(s: &str) -> String {
    s.bytes()
        .map(|b| {
            if b.is_ascii_alphanumeric() || b"-_.~".contains(&b) {
                (b as char).to_string()
            } else {
                format!("%{b:02X}")
            }
        })
        .collect()
}

pub fn content_type(path: &str) -> &'static str {
    match path.rsplit('.').next().unwrap_or("") {
        "html" => "text/html; charset=utf-8",
        "js" | "mjs" => "text/javascript; charset=utf-8",
        "css" => "text/css; charset=utf-8",
        "wasm" => "application/wasm",
        "json" => "application/json",
        "svg" => "image/svg+xml",
        "png" => "image/png",
        "ico" => "image/x-icon",
        "wgsl" | "txt" => "text/plain; charset=utf-8",
        _ => "application/octet-stream",
    }
}

pub fn write_response(stream: &TcpStream, r: &Response, head_only: bool) -> std::io::Result<()> {
    let mut head = format!(
        "HTTP/1.1 {} {}\r\nContent-Type: {}\r\nContent-Length: {}\r\nConnection: close\r\nCache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\n",
        r.status,
        r.reason,
        r.content_type,
        r.body.len()
    );
    // Nothing leaves the machine: the page may only talk to this server.
    head.push_str("Content-Security-Policy: default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; worker-src 'self'; img-src 'self' blob: data:; style-src 'self' 'unsafe-inline'; connect-src 'self'\r\n");
    for (k, v) in &r.extra {
        head.push_str(&format!("{k}: {v}\r\n"));
    }
    head.push_str("\r\n");
    let mut s = stream;
    s.write_all(head.as_bytes())?;
    if !head_only {
        s.write_all(&r.body)?;
    }
    s.flush()
}

/// Lingering close: after the response, stop writing and drain what the
/// client still sends (bounded in bytes and time), so closing does not
/// reset the connection before the client has read the answer.
pub fn linger(stream: &TcpStream) {
    let _ = stream.shutdown(std::net::Shutdown::Write);
    let deadline = Instant::now() + Duration::from_millis(500);
    let mut r = DeadlineReader { stream, deadline };
    let mut buf = [0u8; 4096];
    let mut total = 0;
    while total < (1 << 20) {
        match r.read(&mut buf) {
            Ok(0) | Err(_) => break,
            Ok(n) => total += n,
        }
    }
}
