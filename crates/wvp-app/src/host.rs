//! What the app tells and asks of the page that embeds it: callbacks, requests, start options, notices.

use std::cell::RefCell;
use std::rc::Rc;

use crate::page::PageInput;

/// Receives a text, e.g. the trace JSON.
pub type TextCallback = Box<dyn FnMut(&str)>;

/// Something the app asks of the page that embeds it.
#[derive(Debug, Clone)]
pub enum PageRequest {
    /// Let the user pick a scene file; answer with [`crate::ExplorerApp::scene_file_loaded`].
    OpenSceneFile,
    /// Read a file dropped on the page; answer with [`crate::ExplorerApp::scene_file_loaded`].
    ReadDroppedFile(egui::DroppedFileHandle),
    /// Offer `bytes` as a download called `file_name`.
    Download {
        /// The suggested file name.
        file_name: String,
        /// Its MIME type.
        mime: &'static str,
        /// The contents.
        bytes: Vec<u8>,
    },
    /// Offer an RGBA image (rows top to bottom) as a PNG download called `file_name`.
    DownloadImage {
        /// The suggested file name.
        file_name: String,
        /// Width in pixels.
        width: usize,
        /// Height in pixels.
        height: usize,
        /// Tightly packed RGBA8.
        rgba: Vec<u8>,
    },
    /// Show the trace as HTML tables, outside the canvas.
    ShowTextView,
    /// Give the keyboard focus back to the page (Esc).
    ReleaseFocus,
}

/// Callbacks for the page that embeds the app (the web entry exposes them as `window.wvp`).
#[derive(Default)]
pub struct Hooks {
    /// Called with the link fragment of the state whenever the state changes (and once at start).
    pub state_changed: Option<TextCallback>,
    /// Called with the scene JSON whenever the scene changes; not at start (the page asks for
    /// the start's scene when it wants it: its JSON is work the first frame need not wait for).
    pub scene_changed: Option<TextCallback>,
    /// Called once, after the first frame has been rendered.
    pub first_frame: Option<Box<dyn FnOnce()>>,
    /// Called once, at the end of the first frame in which a 3D view was drawn on the GPU (they
    /// follow the first frame, see [`crate::views3d::Gpu`]).
    pub views_drawn: Option<Box<dyn FnOnce()>>,
    /// Called at the end of every frame with the number of frames so far: the page shows it as
    /// `window.wvp.frameCount`, so that a test can wait for the frame that follows its input.
    pub frame_done: Option<Box<dyn FnMut(u64)>>,
    /// Called with the report (JSON) of every exercise check: the Check button's, and
    /// [`crate::ExplorerApp::exercise_submit`]'s.
    pub exercise_checked: Option<TextCallback>,
    /// Things the app asks the page to do; without it, those menu items are not shown.
    pub request: Option<Box<dyn FnMut(PageRequest)>>,
    /// Written after every frame, for the page's event handlers.
    pub page_input: Option<Rc<RefCell<PageInput>>>,
    /// The page's address without the fragment, for "Copy link".
    pub base_url: Option<String>,
}

/// How the app was opened: the page address's query and fragment (`location.search`,
/// `location.hash`), with or without their `?` and `#`, and the reader's languages.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct StartOptions {
    /// E.g. `panel=quaternions&ui=compact`.
    pub query: String,
    /// E.g. `ship.rotation.euler.yaw_deg=90`.
    pub fragment: String,
    /// The reader's languages, most preferred first (the browser's `navigator.languages`,
    /// e.g. `["de-DE", "en"]`): the first decides the decimal separator when the link does not
    /// say ([`wvp_core::format::decimal_for_languages`]). Empty: the decimal point.
    pub languages: Vec<String>,
}

/// A message shown under the tab bar until dismissed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Notice {
    /// The text.
    pub text: String,
    /// Whether it reports a problem (shown in the error colour) or just information.
    pub problem: bool,
}
