//! Coverage-guided fuzzing of the PNG decoder through sh9-io's own entry
//! point (`load_bytes`, which sniffs the format; the name's extension is
//! the fallback hint). Any panic, abort, leak or out-of-memory is a finding.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(e) = sh9_io::load_bytes(data, "fuzz.png") {
        // Every refusal is one line naming the file.
        let msg = e.to_string();
        assert!(msg.contains("fuzz.png") && !msg.contains('\n'), "{msg}");
    }
});
