//! Coverage-guided fuzzing of the PFM decoder through sh9-io's own entry
//! point (`load_bytes`, which sniffs the format; the name's extension is
//! the fallback hint). Any panic, abort, leak or out-of-memory is a finding.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(e) = sh9_io::load_bytes(data, "fuzz.pfm") {
        // Every refusal is one line naming the file.
        let msg = e.to_string();
        assert!(msg.contains("fuzz.pfm") && !msg.contains('\n'), "{msg}");
    }
});
