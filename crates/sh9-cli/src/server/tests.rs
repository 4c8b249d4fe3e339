//! Loopback tests of the server; every loop is bounded in count and time.

use super::http::{clean_path, MAX_HEAD};
use super::*;
use std::io::{Read, Write};
use std::net::{Ipv4Addr, TcpStream};
use std::time::Instant;

static FILES: &[(&str, &[u8])] = &[
    ("/index.html", b"<html>hi</html>"),
    ("/assets/a.wasm", b"\0asm"),
];

/// A server on a free loopback port with these limits; returns its address.
fn start_with(probe: Option<(String, Vec<u8>)>, limits: Limits) -> SocketAddr {
    let l = TcpListener::bind((Ipv4Addr::LOCALHOST, 0)).unwrap();
    let addr = l.local_addr().unwrap();
    let site = Arc::new(Site {
        files: FILES,
        probe,
        limits,
    });
    std::thread::spawn(move || serve(l, site, Arc::new(AtomicBool::new(false))));
    addr
}

fn start(probe: Option<(String, Vec<u8>)>) -> SocketAddr {
    start_with(probe, Limits::default())
}

/// Reads a whole response; returns (status, head, body).
fn read_response(s: &mut TcpStream) -> (u16, String, Vec<u8>) {
    s.set_read_timeout(Some(Duration::from_secs(20))).unwrap();
    let mut buf = Vec::new();
    let _ = s.read_to_end(&mut buf);
    let split = buf
        .windows(4)
        .position(|w| w == b"\r\n\r\n")
        .unwrap_or_else(|| panic!("no response head in {:?}", String::from_utf8_lossy(&buf)));
    let head = String::from_utf8_lossy(&buf[..split]).into_owned();
    let status = head[9..12].parse().unwrap();
    (status, head, buf[split + 4..].to_vec())
}

/// Sends a raw request, returns (status, head, body).
fn get(addr: SocketAddr, raw: &str) -> (u16, String, Vec<u8>) {
    let mut s = TcpStream::connect(addr).unwrap();
    s.write_all(raw.as_bytes()).unwrap();
    read_response(&mut s)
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
    let absolute = format!(
        "GET http://x/ HTTP/1.1\r\nHost: 127.0.0.1:{}\r\n\r\n",
        a.port()
    );
    assert_eq!(get(a, &absolute).0, 400);
}

#[test]
fn checks_host_and_request_line() {
    let a = start(None);
    assert_eq!(
        get(a, "GET / HTTP/1.1\r\nHost: evil.example:80\r\n\r\n").0,
        421
    );
    assert_eq!(get(a, "GET / HTTP/1.1\r\n\r\n").0, 421);
    let lower = format!("GET / HTTP/1.1\r\nhost: localhost:{}\r\n\r\n", a.port());
    assert_eq!(get(a, &lower).0, 200);
    assert_eq!(get(a, "BROKEN\r\n\r\n").0, 400);
    let huge = format!("GET / HTTP/1.1\r\nX: {}\r\n\r\n", "a".repeat(MAX_HEAD));
    assert_eq!(get(a, &huge).0, 400);
}

#[test]
fn several_host_headers_are_refused() {
    let a = start(None);
    let p = a.port();
    // The good name first or second: either way a 400, never "first wins".
    for raw in [
        format!("GET / HTTP/1.1\r\nHost: 127.0.0.1:{p}\r\nHost: evil.example\r\n\r\n"),
        format!("GET / HTTP/1.1\r\nHost: evil.example\r\nHost: 127.0.0.1:{p}\r\n\r\n"),
        format!("GET / HTTP/1.1\r\nHost: 127.0.0.1:{p}\r\nhost : 127.0.0.1:{p}\r\n\r\n"),
    ] {
        let (s, _, body) = get(a, &raw);
        assert_eq!(s, 400, "{raw:?}");
        assert!(String::from_utf8_lossy(&body).contains("several Host headers"));
    }
}

#[test]
fn slow_head_gets_408_at_the_deadline() {
    let deadline = Duration::from_millis(400);
    let a = start_with(
        None,
        Limits {
            head_deadline: deadline,
            ..Limits::default()
        },
    );
    let mut s = TcpStream::connect(a).unwrap();
    let t0 = Instant::now();
    s.write_all(b"GET / HTTP/1.1\r\n").unwrap();
    // One header byte every 50 ms: each read is quick, so only a deadline
    // for the whole head stops it. At most 100 bytes (5 s).
    for _ in 0..100 {
        if s.write_all(b"X").is_err() || t0.elapsed() > Duration::from_secs(5) {
            break;
        }
        std::thread::sleep(Duration::from_millis(50));
        // Stop trickling once the server has answered.
        s.set_nonblocking(true).unwrap();
        let mut peek = [0u8; 1];
        let answered = matches!(s.peek(&mut peek), Ok(n) if n > 0);
        s.set_nonblocking(false).unwrap();
        if answered {
            break;
        }
    }
    let (status, _, _) = read_response(&mut s);
    let took = t0.elapsed();
    assert_eq!(status, 408);
    // The deadline, plus scheduling slack on a loaded 2-core machine.
    assert!(
        took >= deadline && took < Duration::from_secs(4),
        "{took:?}"
    );
}

#[test]
fn caps_concurrent_connections() {
    let a = start_with(
        None,
        Limits {
            max_connections: 2,
            head_deadline: Duration::from_secs(20),
            ..Limits::default()
        },
    );
    // Two idle clients take both slots (each handler waits for a head).
    let idle: Vec<TcpStream> = (0..2).map(|_| TcpStream::connect(a).unwrap()).collect();
    // The accept loop takes them in order; give it a moment, bounded.
    let mut third = None;
    for _ in 0..50 {
        let mut s = TcpStream::connect(a).unwrap();
        s.write_all(format!("GET / HTTP/1.1\r\nHost: 127.0.0.1:{}\r\n\r\n", a.port()).as_bytes())
            .unwrap();
        let (status, head, _) = read_response(&mut s);
        if status == 503 {
            assert!(head.contains("Retry-After: 1"), "{head}");
            third = Some(status);
            break;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    assert_eq!(third, Some(503), "a third connection was served");
    // Closing the idle ones frees the slots: a request is served again.
    drop(idle);
    let mut served = false;
    for _ in 0..100 {
        if req(a, "GET", "/").0 == 200 {
            served = true;
            break;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    assert!(served, "slots were not released");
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
