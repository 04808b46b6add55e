//! The explorer in a native window.

fn main() -> eframe::Result {
    eframe::run_native(
        "wvp-explorer",
        wvp_app::native_options(),
        Box::new(|cc| {
            Ok(Box::new(wvp_app::ExplorerApp::new(
                cc,
                wvp_app::Hooks::default(),
            )))
        }),
    )
}
