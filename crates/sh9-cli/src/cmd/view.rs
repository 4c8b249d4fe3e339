//! `sh9 view`: the browser viewer, served from the binary on loopback.
//!
//! The page (web/, built into web/dist/ by scripts/setup.d/40-web.sh) is
//! embedded at compile time by build.rs (`$OUT_DIR/web_assets.rs`); a build
//! without web/dist still compiles and `sh9 view` then says how to build the
//! page. The server is a minimal HTTP/1.1 responder on std::net: GET and
//! HEAD of the embedded files, `Connection: close`, one thread per
//! connection; it binds 127.0.0.1 only, answers only requests whose Host is
//! that loopback address (no DNS rebinding), and refuses any path that is
//! not one of its files (`..` segments, encoded or not, are a 400).
//! `sh9 view FILE` also serves FILE's bytes at the fixed URL `/api/probe`
//! (its name in the `X-Sh9-Name` header), which the page loads at start.

use crate::error::{CliError, Result};
use clap::Args;
use std::io::{BufRead, BufReader, Read, Write};
use std::net::{Ipv4Addr, SocketAddr, TcpListener, TcpStream};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

mod assets {
    include!(concat!(env!("OUT_DIR"), "/web_assets.rs"));
}

const EXAMPLES: &str = "Examples:
  sh9 view                          # the viewer with the embedded default map
  sh9 view probe.hdr --open         # open the browser with probe.hdr loaded
  sh9 view --port 8099 sky.exr      # a fixed port (default: a free one)";

#[derive(Args, Debug)]
#[command(before_help = EXAMPLES)]
pub struct ViewArgs {
    /// Environment map the page loads at start (served at /api/probe);
    /// without it the page shows the embedded default map.
    #[arg(value_name = "FILE")]
    pub file: Option<PathBuf>,

    /// TCP port on 127.0.0.1 (default: a free port chosen by the system).
    #[arg(long)]
    pub port: Option<u16>,

    /// Open the page in the default browser (xdg-open).
    #[arg(long)]
    pub open: bool,
}

/// What the server serves: files by URL path, and the optional probe.
pub struct Site {
    pub files: &'static [(&'static str, &'static [u8])],
    pub probe: Option<(String, Vec<u8>)>,
}

/// The largest request head read (request line and headers).
const MAX_HEAD: usize = 16 * 1024;

pub fn run(args: ViewArgs) -> Result<()> {
    if assets::FILES.is_empty() {
        return Err(CliError::runtime(
            "the viewer page is not built into this binary: run `bash scripts/setup.d/40-web.sh` (needs node and npm; it builds web/dist), then rebuild sh9 (`cargo build -p sh9-cli`)",
        ));
    }
    let probe = match &args.file {
        None => None,
        Some(p) => {
            let bytes = std::fs::read(p)
                .map_err(|e| sh9_io::IoError::from_read(&p.display().to_string(), &e))?;
            // Decode once here so a bad file fails now, with the CLI's message.
            sh9_io::load_bytes(&bytes, &p.display().to_string())?;
            let name = p
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_else(|| "probe".into());
            Some((name, bytes))
        }
    };
    let listener =
        TcpListener::bind((Ipv4Addr::LOCALHOST, args.port.unwrap_or(0))).map_err(|e| {
            CliError::runtime(format!(
                "cannot listen on 127.0.0.1:{}: {e}",
                args.port.unwrap_or(0)
            ))
        })?;
    let addr = listener
        .local_addr()
        .map_err(|e| CliError::runtime(e.to_string()))?;
    let url = format!("http://{addr}/");
    println!("sh9 view: serving {url}  (Ctrl-C to stop)");
    let _ = std::io::stdout().flush();
    let stop = Arc::new(AtomicBool::new(false));
    {
        let stop = stop.clone();
        ctrlc::set_handler(move || {
            stop.store(true, Ordering::SeqCst);
            // Wake the blocking accept() so the loop sees the flag.
            let _ = TcpStream::connect_timeout(&addr, Duration::from_millis(200));
        })
        .map_err(|e| CliError::runtime(format!("cannot install the Ctrl-C handler: {e}")))?;
    }
    if args.open {
        open_browser(&url);
    }
    let site = Arc::new(Site {
        files: assets::FILES,
        probe,
    });
    serve(listener, site, stop);
    eprintln!("sh9 view: stopped");
    Ok(())
}

fn open_browser(url: &str) {
    match std::process::Command::new("xdg-open")
        .arg(url)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
    {
        Ok(_) => {}
        Err(e) => eprintln!("sh9 view: could not run xdg-open ({e}); open {url} yourself"),
    }
}

/// Accepts connections until `stop` is set, one thread each.
pub fn serve(listener: TcpListener, site: Arc<Site>, stop: Arc<AtomicBool>) {
    let addr = listener.local_addr().ok();
    for conn in listener.incoming() {
        if stop.load(Ordering::SeqCst) {
            break;
        }
        let Ok(stream) = conn else { continue };
        let site = site.clone();
        std::thread::spawn(move || {
            let _ = handle(stream, &site, addr);
        });
    }
}

struct Response {
    status: u16,
    reason: &'static str,
    content_type: &'static str,
    body: Vec<u8>,
    extra: Vec<(&'static str, String)>,
}

impl Response {
    fn text(status: u16, reason: &'static str, msg: &str) -> Response {
        Response {
            status,
            reason,
            content_type: "text/plain; charset=utf-8",
            body: format!("{status} {reason}: {msg}\n").into_bytes(),
            extra: Vec::new(),
        }
    }
}

fn handle(stream: TcpStream, site: &Site, addr: Option<SocketAddr>) -> std::io::Result<()> {
    stream.set_read_timeout(Some(Duration::from_secs(10)))?;
    stream.set_write_timeout(Some(Duration::from_secs(30)))?;
    let mut reader = BufReader::new(stream.try_clone()?);
    let head = match read_head(&mut reader) {
        Ok(h) => h,
        Err(msg) => return write(stream, &Response::text(400, "Bad Request", &msg), false),
    };
    let (resp, head_only) = respond(&head, site, addr);
    write(stream, &resp, head_only)
}

/// Lingering close: after the response, stop writing and drain what the
/// client still sends (bounded), so closing does not reset the connection
/// before the client has read the answer.
fn linger(stream: &mut TcpStream) {
    let _ = stream.shutdown(std::net::Shutdown::Write);
    let _ = stream.set_read_timeout(Some(Duration::from_millis(500)));
    let mut buf = [0u8; 4096];
    let mut total = 0;
    while total < (1 << 20) {
        match stream.read(&mut buf) {
            Ok(0) | Err(_) => break,
            Ok(n) => total += n,
        }
    }
}

/// Request line and headers, up to the blank line.
fn read_head(r: &mut impl BufRead) -> std::result::Result<Vec<String>, String> {
    let mut lines = Vec::new();
    let mut total = 0;
    loop {
        let mut line = Vec::new();
        let n = r
            .by_ref()
            .take((MAX_HEAD - total + 1) as u64)
            .read_until(b'\n', &mut line)
            .map_err(|e| e.to_string())?;
        if n == 0 {
            return Err("connection closed before the end of the request head".into());
        }
        total += n;
        if total > MAX_HEAD {
            return Err("request head too large".into());
        }
        let s = String::from_utf8(line).map_err(|_| "request head is not UTF-8".to_string())?;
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

/// The response to a request head; the bool says "HEAD: no body".
fn respond(head: &[String], site: &Site, addr: Option<SocketAddr>) -> (Response, bool) {
    let mut parts = head[0].split(' ');
    let (method, target, version) = (
        parts.next().unwrap_or(""),
        parts.next().unwrap_or(""),
        parts.next().unwrap_or(""),
    );
    if !version.starts_with("HTTP/1.") || parts.next().is_some() {
        return (
            Response::text(400, "Bad Request", "malformed request line"),
            false,
        );
    }
    let head_only = method == "HEAD";
    if method != "GET" && !head_only {
        let mut r = Response::text(405, "Method Not Allowed", "only GET and HEAD");
        r.extra.push(("Allow", "GET, HEAD".into()));
        return (r, false);
    }
    if let Some(a) = addr {
        let host = head[1..].iter().find_map(|h| {
            h.split_once(':')
                .filter(|(k, _)| k.eq_ignore_ascii_case("host"))
                .map(|(_, v)| v.trim().to_owned())
        });
        let ok = [
            format!("127.0.0.1:{}", a.port()),
            format!("localhost:{}", a.port()),
        ];
        if !host
            .map(|h| ok.iter().any(|o| o.eq_ignore_ascii_case(&h)))
            .unwrap_or(false)
        {
            return (
                Response::text(
                    421,
                    "Misdirected Request",
                    "Host must be 127.0.0.1 or localhost with this port",
                ),
                head_only,
            );
        }
    }
    let path = match clean_path(target) {
        Ok(p) => p,
        Err(msg) => return (Response::text(400, "Bad Request", &msg), head_only),
    };
    if path == "/api/probe" {
        return match &site.probe {
            Some((name, bytes)) => {
                let mut r = Response {
                    status: 200,
                    reason: "OK",
                    content_type: "application/octet-stream",
                    body: bytes.clone(),
                    extra: Vec::new(),
                };
                r.extra.push(("X-Sh9-Name", percent_encode(name)));
                (r, head_only)
            }
            // No map given: 204, not a 404 the browser would log as an
            // error on every load (the page then shows its embedded map).
            None => (
                Response {
                    status: 204,
                    reason: "No Content",
                    content_type: "text/plain; charset=utf-8",
                    body: Vec::new(),
                    extra: Vec::new(),
                },
                head_only,
            ),
        };
    }
    let key = if path == "/" {
        "/index.html"
    } else {
        path.as_str()
    };
    match site.files.iter().find(|(p, _)| *p == key) {
        Some((p, body)) => (
            Response {
                status: 200,
                reason: "OK",
                content_type: content_type(p),
                body: body.to_vec(),
                extra: Vec::new(),
            },
            head_only,
        ),
        None => (Response::text(404, "Not Found", "no such file"), head_only),
    }
}

/// The decoded path of a request target, refusing anything that could name
/// a file outside the site: `..` or `.` segments (also percent-encoded),
/// backslashes, NUL, invalid escapes, non-UTF-8, absolute-form URLs.
pub fn clean_path(target: &str) -> std::result::Result<String, String> {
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

fn percent_encode(s: &str) -> String {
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

fn content_type(path: &str) -> &'static str {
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

fn write(mut stream: TcpStream, r: &Response, head_only: bool) -> std::io::Result<()> {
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
    stream.write_all(head.as_bytes())?;
    if !head_only {
        stream.write_all(&r.body)?;
    }
    stream.flush()?;
    linger(&mut stream);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    static FILES: &[(&str, &[u8])] = &[
        ("/index.html", b"<html>hi</html>"),
        ("/assets/a.wasm", b"\0asm"),
    ];

    /// A server on a free loopback port; returns its address.
    fn start(probe: Option<(String, Vec<u8>)>) -> SocketAddr {
        let l = TcpListener::bind((Ipv4Addr::LOCALHOST, 0)).unwrap();
        let addr = l.local_addr().unwrap();
        let site = Arc::new(Site {
            files: FILES,
            probe,
        });
        std::thread::spawn(move || serve(l, site, Arc::new(AtomicBool::new(false))));
        addr
    }

    /// Sends a raw request, returns (status, headers+body as text, body bytes).
    fn get(addr: SocketAddr, raw: &str) -> (u16, String, Vec<u8>) {
        let mut s = TcpStream::connect(addr).unwrap();
        s.write_all(raw.as_bytes()).unwrap();
        let mut buf = Vec::new();
        s.read_to_end(&mut buf).unwrap();
        let split = buf.windows(4).position(|w| w == b"\r\n\r\n").unwrap();
        let head = String::from_utf8_lossy(&buf[..split]).into_owned();
        let status = head[9..12].parse().unwrap();
        (status, head, buf[split + 4..].to_vec())
    }

    fn req(addr: SocketAddr, method: &str, path: &str) -> (u16, String, Vec<u8>) {
        get(
            addr,
            &format!(
                "{method} {path} HTTP/1.1\r\nHost: 127.0.0.1:{}\r\n\r\n",
                addr.port()
            ),
        )
    }

    #[test]
    fn serves_files_with_types_and_index() {
        let a = start(None);
        let (s, h, b) = req(a, "GET", "/");
        assert_eq!((s, b.as_slice()), (200, &b"<html>hi</html>"[..]));
        assert!(h.contains("text/html") && h.contains("Content-Length: 15"));
        let (s, h, _) = req(a, "GET", "/assets/a.wasm?v=1");
        assert!(s == 200 && h.contains("application/wasm"));
        let (s, _, b) = req(a, "HEAD", "/index.html");
        assert!(s == 200 && b.is_empty());
        assert_eq!(req(a, "GET", "/nope.js").0, 404);
        assert_eq!(req(a, "POST", "/").0, 405);
        // No map given: the page falls back to its embedded one. Regression
        // (issue 16, point 10): a 404 here was a console error on each load.
        assert_eq!(req(a, "GET", "/api/probe").0, 204);
    }

    #[test]
    fn refuses_traversal_plain_and_encoded() {
        let a = start(None);
        for p in [
            "/../Cargo.toml",
            "/assets/../../etc/passwd",
            "/%2e%2e/Cargo.toml",
            "/%2E%2E%2fetc%2fpasswd",
            "/assets/%2e%2e/%2e%2e/etc/passwd",
            "/..%5c..%5cwindows",
            "/a%00b",
            "/%zz",
        ] {
            assert_eq!(req(a, "GET", p).0, 400, "{p}");
        }
        assert_eq!(
            get(a, "GET http://evil/ HTTP/1.1\r\nHost: x\r\n\r\n").0,
            421
        );
        assert_eq!(
            get(
                a,
                &format!(
                    "GET http://x/ HTTP/1.1\r\nHost: 127.0.0.1:{}\r\n\r\n",
                    a.port()
                )
            )
            .0,
            400
        );
    }

    #[test]
    fn checks_host_and_request_line() {
        let a = start(None);
        assert_eq!(
            get(a, "GET / HTTP/1.1\r\nHost: evil.example:80\r\n\r\n").0,
            421
        );
        assert_eq!(get(a, "GET / HTTP/1.1\r\n\r\n").0, 421);
        assert_eq!(
            get(
                a,
                &format!("GET / HTTP/1.1\r\nhost: localhost:{}\r\n\r\n", a.port())
            )
            .0,
            200
        );
        assert_eq!(get(a, "BROKEN\r\n\r\n").0, 400);
        let huge = format!("GET / HTTP/1.1\r\nX: {}\r\n\r\n", "a".repeat(MAX_HEAD));
        assert_eq!(get(a, &huge).0, 400);
    }

    #[test]
    fn serves_the_probe_at_its_fixed_url() {
        let a = start(Some(("my map.hdr".into(), b"#?RADIANCE\n".to_vec())));
        let (s, h, b) = req(a, "GET", "/api/probe");
        assert_eq!((s, b.as_slice()), (200, &b"#?RADIANCE\n"[..]));
        assert!(h.contains("X-Sh9-Name: my%20map.hdr"), "{h}");
    }

    #[test]
    fn clean_path_keeps_ordinary_names() {
        assert_eq!(
            clean_path("/assets/x%20y.js?q=..").unwrap(),
            "/assets/x y.js"
        );
        assert_eq!(clean_path("/").unwrap(), "/");
        assert!(clean_path("").is_err());
    }
}
