//! The touch gate: one finger scrolls the page, as on any web page; two pass to egui's multi-touch.

use egui::{Id, Pos2, Vec2};

/// Tells the touch gate that the pointer pressed next is a finger (`true`) or a mouse or pen:
/// the web page calls this from its own `pointerdown` listener, which runs before eframe's.
pub fn set_touch_pointer(ctx: &egui::Context, touch: bool) {
    ctx.data_mut(|d| d.insert_temp(touch_pointer_id(), touch));
}

fn touch_pointer_id() -> Id {
    Id::unique("wvp-touch-pointer")
}

/// How far, in points, a finger moves before its gesture counts as a scroll or a drag.
pub const TOUCH_SLOP: f32 = 8.0;

/// What one finger on the screen is doing.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
enum Gesture {
    /// No finger, or a mouse.
    #[default]
    Idle,
    /// A finger is down at `start` and has not moved far: a tap, a scroll or a drag to come.
    /// egui has not seen its press yet.
    Pending { start: Pos2 },
    /// It moved vertically first: it scrolls the page, and egui never sees its press.
    Scrolling { last: Pos2 },
    /// It moved sideways first: egui sees it as a drag of the control under it (a number's
    /// value, a table's sideways scroll).
    Dragging,
    /// Two or more fingers: egui's multi-touch (a view's orbit and pinch); no press delivered
    /// unless one was before the second finger came.
    Multi { pressed: bool },
}

/// An [`egui::Plugin`] that makes one finger scroll the page: a touch that starts by moving
/// vertically reaches egui as wheel steps (the page's scroll areas scroll, no number changes
/// and no view orbits); one that starts sideways is the drag it was (a number's horizontal
/// drag); a tap is a click; two fingers pass to egui's multi-touch. Mouse input passes as it
/// is. Installed by the app on its context.
#[derive(Debug, Default)]
pub struct TouchGate {
    gesture: Gesture,
    fingers: usize,
}

impl TouchGate {
    /// The events of one frame's input, with the one-finger gestures rewritten.
    fn filter(&mut self, events: Vec<egui::Event>, touch_pointer: bool) -> Vec<egui::Event> {
        use egui::{Event, PointerButton, TouchPhase};
        // A press is a finger's when the page said so, or when a touch starts with it.
        let touch_batch = touch_pointer
            || events.iter().any(|e| {
                matches!(
                    e,
                    Event::Touch {
                        phase: TouchPhase::Start,
                        ..
                    }
                )
            });
        let mut out = Vec::with_capacity(events.len());
        for e in events {
            match e {
                Event::Touch { phase, .. } => {
                    match phase {
                        TouchPhase::Start => self.fingers += 1,
                        TouchPhase::End | TouchPhase::Cancel => {
                            self.fingers = self.fingers.saturating_sub(1);
                        }
                        TouchPhase::Move => {}
                    }
                    if self.fingers >= 2 {
                        self.gesture = match self.gesture {
                            Gesture::Dragging => Gesture::Multi { pressed: true },
                            Gesture::Multi { pressed } => Gesture::Multi { pressed },
                            _ => Gesture::Multi { pressed: false },
                        };
                    }
                    out.push(e);
                }
                Event::PointerButton {
                    pos,
                    button: PointerButton::Primary,
                    pressed: true,
                    ..
                } => {
                    if !touch_batch {
                        // A mouse or a pen: as it is.
                        self.gesture = Gesture::Idle;
                        out.push(e);
                    } else if self.gesture == Gesture::Idle {
                        self.gesture = Gesture::Pending { start: pos };
                        out.push(Event::PointerMoved(pos));
                    }
                    // Otherwise a finger already down: eframe reports a finger's press twice
                    // (pointerdown, then touchstart).
                }
                Event::PointerMoved(pos) => match self.gesture {
                    Gesture::Pending { start } => {
                        let d = pos - start;
                        if d.length() > TOUCH_SLOP {
                            if d.y.abs() >= d.x.abs() {
                                self.gesture = Gesture::Scrolling { last: pos };
                                out.push(wheel(d));
                            } else {
                                self.gesture = Gesture::Dragging;
                                out.push(press(start, true));
                                out.push(e);
                            }
                        } else {
                            out.push(e);
                        }
                    }
                    Gesture::Scrolling { last } => {
                        self.gesture = Gesture::Scrolling { last: pos };
                        out.push(wheel(pos - last));
                    }
                    Gesture::Idle | Gesture::Dragging | Gesture::Multi { .. } => out.push(e),
                },
                Event::PointerButton {
                    button: PointerButton::Primary,
                    pressed: false,
                    pos,
                    ..
                } => {
                    match self.gesture {
                        Gesture::Pending { start } => {
                            // A tap: the click it was.
                            out.push(press(start, true));
                            out.push(press(pos, false));
                        }
                        Gesture::Scrolling { .. } | Gesture::Multi { pressed: false } => {}
                        Gesture::Idle | Gesture::Dragging | Gesture::Multi { pressed: true } => {
                            out.push(e);
                        }
                    }
                    if self.fingers <= 1 {
                        self.gesture = Gesture::Idle;
                    }
                }
                other => out.push(other),
            }
        }
        if self.fingers == 0 && matches!(self.gesture, Gesture::Multi { .. }) {
            self.gesture = Gesture::Idle;
        }
        out
    }
}

fn press(pos: Pos2, pressed: bool) -> egui::Event {
    egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: egui::Modifiers::NONE,
    }
}

/// A finger's movement of `d` as a wheel step: the content follows the finger.
fn wheel(d: Vec2) -> egui::Event {
    egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: d,
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Unknown,
        modifiers: egui::Modifiers::NONE,
    }
}

impl egui::Plugin for TouchGate {
    fn debug_name(&self) -> &'static str {
        "wvp touch gate"
    }

    fn input_hook(&mut self, ctx: &egui::Context, input: &mut egui::RawInput) {
        if input.events.is_empty() {
            return;
        }
        let touch = ctx.data(|d| d.get_temp::<bool>(touch_pointer_id()).unwrap_or(false));
        let events = std::mem::take(&mut input.events);
        input.events = self.filter(events, touch);
    }
}
