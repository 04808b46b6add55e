//! The explorer in a native window.

fn main() -> eframe::Result {
    eframe::run_native(
        "wvp-explorer",
        wvp_app::native_options(),
        Box::new(|cc| {
            // The same links as the web page: `wvp-explorer 'ship.rotation.euler.yaw_deg=90'`.
            let start = wvp_app::StartOptions {
                query: String::new(),
                fragment: std::env::args().nth(1).unwrap_or_default(),
            };
            Ok(Box::new(wvp_app::ExplorerApp::new(
                cc,
                wvp_app::Hooks::default(),
                &start,
            )))
        }),
    )
}
