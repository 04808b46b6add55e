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
                // POSIX's order: LC_ALL, then LC_NUMERIC, then LANG decide how numbers read.
                languages: ["LC_ALL", "LC_NUMERIC", "LANG"]
                    .iter()
                    .filter_map(|k| std::env::var(k).ok())
                    .find(|v| !v.is_empty())
                    .into_iter()
                    .collect(),
            };
            Ok(Box::new(wvp_app::ExplorerApp::new(
                cc,
                wvp_app::Hooks::default(),
                &start,
            )))
        }),
    )
}
