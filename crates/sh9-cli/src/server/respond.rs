//! Routing: the response to a request head (method, Host, path).

use super::http::{clean_path, content_type, percent_encode, Response};
use super::Site;
use std::net::SocketAddr;

/// The `Host` header: exactly one must be present and name this server on
/// loopback, which defeats DNS rebinding (a page of another origin that
/// resolves its name to 127.0.0.1 still sends its own name).
fn check_host(head: &[String], addr: SocketAddr) -> Option<Response> {
    let hosts: Vec<String> = head[1..]
        .iter()
        .filter_map(|h| {
            h.split_once(':')
                .filter(|(k, _)| k.trim().eq_ignore_ascii_case("host"))
                .map(|(_, v)| v.trim().to_owned())
        })
        .collect();
    if hosts.len() > 1 {
        // RFC 9112 3.2: a request with more than one Host field is a 400.
        return Some(Response::text(400, "Bad Request", "several Host headers"));
    }
    let ok = [
        format!("127.0.0.1:{}", addr.port()),
        format!("localhost:{}", addr.port()),
    ];
    let good = hosts
        .first()
        .is_some_and(|h| ok.iter().any(|o| o.eq_ignore_ascii_case(h)));
    (!good).then(|| {
        Response::text(
            421,
            "Misdirected Request",
            "Host must be 127.0.0.1 or localhost with this port",
        )
    })
}

/// The response to a request head; the bool says "HEAD: no body".
pub fn respond(head: &[String], site: &Site, addr: Option<SocketAddr>) -> (Response, bool) {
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
    if let Some(refusal) = addr.and_then(|a| check_host(head, a)) {
        return (refusal, head_only);
    }
    let path = match clean_path(target) {
        Ok(p) => p,
        Err(msg) => return (Response::text(400, "Bad Request", &msg), head_only),
    };
    if path == "/api/probe" {
        return (probe(site), head_only);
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

fn probe(site: &Site) -> Response {
    match &site.probe {
        Some((name, bytes)) => {
            let mut r = Response {
                status: 200,
                reason: "OK",
                content_type: "application/octet-stream",
                body: bytes.clone(),
                extra: Vec::new(),
            };
            r.extra.push(("X-Sh9-Name", percent_encode(name)));
            r
        }
        // No map given: 204, not a 404 the browser would log as an error
        // on every load (the page then shows its embedded map).
        None => Response {
            status: 204,
            reason: "No Content",
            content_type: "text/plain; charset=utf-8",
            body: Vec::new(),
            extra: Vec::new(),
        },
    }
}
