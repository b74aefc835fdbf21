//! SIGINT and SIGTERM cancel the running command at its next safe point (issue #15, class 6).
//!
//! The first signal sets the flag of one process-wide [`moo::CancelToken`]: `plan` stops its
//! optimizer between iterations and its staged output folder is removed
//! (`outfile::OutputClaim`); `bench` starts no new run, stops the running ones between
//! iterations and keeps every finished run for the resume. Files being written at that moment
//! are finished (each write is atomic), so no temporary file is left behind — the default signal
//! action used to kill the process mid-write. A second signal ends the process at once (exit
//! status 130), as users expect of a second Ctrl-C.

use std::sync::OnceLock;

use moo::CancelToken;

static TOKEN: OnceLock<CancelToken> = OnceLock::new();

/// The process-wide token, with the SIGINT/SIGTERM handlers installed on first use.
pub fn cancel_token() -> CancelToken {
    TOKEN
        .get_or_init(|| {
            let token = CancelToken::new();
            for signal in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
                // Order matters: the shutdown check sees the flag as it was before this
                // signal, so only a second signal exits.
                let _ = signal_hook::flag::register_conditional_shutdown(
                    signal,
                    130,
                    token.flag().clone(),
                );
                let _ = signal_hook::flag::register(signal, token.flag().clone());
            }
            token
        })
        .clone()
}
