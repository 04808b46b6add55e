//! The explorer's state as a link: `#ship.rotation.euler.yaw_deg=90&tab=euler`.
//!
//! A link holds only what differs from the starship's defaults, one `key=value` pair per leaf of
//! the [`crate::AppState`] JSON, in the JSON's order, so it stays short and a person can read and edit
//! it. Keys are the JSON paths with the `scene.` and `display.` prefixes left out (`ship.position`,
//! `camera.projection.perspective.near`, `theme`, `scale`, `decimal=comma`), lists of numbers are written with
//! commas (`ship.position=3,-1,-5`), and a list of another length than the default's is written
//! as JSON. Two embed shorthands are read as well: `panel=` for `tab=`, and
//! `ui=compact`, `ui=readonly` or `ui=compact,readonly`. An exercise is written first and short,
//! `ex=world_matrix&seed=3` (and `&key=1` when the key is shown); `ex=` opens the Exercises tab
//! unless the link names another.
//!
//! Reading never fails: a pair that is malformed, names an unknown key (a typo, or a link from
//! another version) or holds an invalid value is left out, and the reason is returned beside the
//! state so the page can say what it ignored, in words about the pair rather than serde's; a
//! display setting out of its range is clamped, and said to be.

mod decode;
mod encode;
mod words;

pub use decode::{Decoded, Ignored, decode, decode_over, describe};
pub use encode::{encode, encode_over};

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::decode::unescape;
    use super::encode::escape;
    use super::*;
    use crate::display::ThemeChoice;
    use crate::state::{AppState, Tab};
    use wvp_core::Quaternion;
    use wvp_core::scene::{Projection, Rotation};

    fn roundtrip(state: &AppState) -> Decoded {
        decode("", &encode(state))
    }

    #[test]
    fn the_default_state_is_the_empty_link() {
        assert_eq!(encode(&AppState::default()), "");
        let d = decode("", "");
        assert_eq!(d.state, AppState::default());
        assert!(d.ignored.is_empty());
        // Only separators: the defaults too, and nothing to report.
        for (query, fragment) in [("?", "#"), ("?&", "#&&"), ("", "&")] {
            let d = decode(query, fragment);
            assert_eq!(d.state, AppState::default(), "{query} {fragment}");
            assert!(d.ignored.is_empty(), "{query} {fragment}: {:?}", d.ignored);
        }
        // A changed value gives its pair; changed back, none.
        let mut s = AppState::default();
        s.scene.ship.position[0] = 4.0;
        assert_eq!(encode(&s), "ship.position=4,-1,-5");
        s.scene.ship.position[0] = AppState::default().scene.ship.position[0];
        assert_eq!(encode(&s), "");
    }

    #[test]
    fn a_changed_angle_is_one_readable_pair() {
        let mut s = AppState::default();
        s.scene.ship.rotation = Rotation::Euler {
            yaw_deg: 90.0,
            pitch_deg: 45.0,
            roll_deg: 0.0,
        };
        s.tab = Tab::Euler;
        // Pairs come in the order of their full JSON paths (scene.…, tab).
        assert_eq!(encode(&s), "ship.rotation.euler.yaw_deg=90&tab=euler");
        assert_eq!(roundtrip(&s).state, s);
    }

    #[test]
    fn lists_of_numbers_use_commas_and_display_settings_have_short_keys() {
        let mut s = AppState::default();
        s.scene.ship.position = [1.5, -2.0, 1e-7];
        s.display.theme = ThemeChoice::Dark;
        s.display.scale = 1.5;
        let link = encode(&s);
        assert_eq!(link, "scale=1.5&theme=dark&ship.position=1.5,-2,1e-7");
        assert_eq!(roundtrip(&s).state, s);
    }

    #[test]
    fn a_variant_switch_round_trips() {
        let mut s = AppState::default();
        s.scene.ship.rotation = Rotation::Quaternion(Quaternion::new(0.5, 0.5, -0.5, 0.5));
        s.scene.camera.projection = s.scene.camera.projection.as_parallel();
        s.scene.camera.view = s.scene.camera.view.as_look_at().unwrap();
        let d = roundtrip(&s);
        assert!(d.ignored.is_empty(), "{:?}", d.ignored);
        assert_eq!(d.state, s);
    }

    #[test]
    fn full_precision_survives() {
        let mut s = AppState::default();
        s.scene.ship.position = [0.1 + 0.2, std::f64::consts::PI, -1.0 / 3.0];
        s.quaternions.angle_deg = 1.0e-300;
        assert_eq!(roundtrip(&s).state, s);
    }

    #[test]
    fn a_model_of_another_size_is_written_as_json() {
        let mut s = AppState::default();
        s.scene.model.vertices.pop();
        s.scene.model.edges.retain(|[a, b]| a != "D" && b != "D");
        let link = encode(&s);
        assert!(link.contains("model.vertices=%5B%7B"), "{link}");
        assert_eq!(roundtrip(&s).state, s);
    }

    #[test]
    fn query_and_embed_shorthands() {
        let d = decode(
            "?panel=quaternions&ui=compact,readonly&theme=light",
            "#scale=2",
        );
        assert!(d.ignored.is_empty(), "{:?}", d.ignored);
        assert_eq!(d.state.tab, Tab::Quaternions);
        assert!(d.state.display.compact && d.state.display.readonly);
        assert_eq!(d.state.display.theme, ThemeChoice::Light);
        assert!((d.state.display.scale - 2.0).abs() < 1e-6);
        // The fragment wins over the query.
        let d = decode("theme=light", "theme=dark");
        assert_eq!(d.state.display.theme, ThemeChoice::Dark);
    }

    #[test]
    fn the_screen_reader_key_is_the_pages_not_a_bad_pair() {
        // `a11y=on` turns the screen reader layer on (crates/wvp-web): no notice, no state.
        let d = decode("?a11y=on&tab=euler", "");
        assert!(d.ignored.is_empty(), "{:?}", d.ignored);
        assert_eq!(d.state.tab, Tab::Euler);
        assert_eq!(decode("?a11y=on", "").state, AppState::default());
    }

    #[test]
    fn bad_pairs_are_ignored_with_a_reason_and_the_rest_applies() {
        let d = decode(
            "",
            "ship.position=1,2,x&tab=nowhere&wobble=3&camera.projection.perspective.near=0.25\
             &novalue&ship.rotation.quaternion.a=1&screen.width=-5&scale=1e999&decimals=99",
        );
        let reasons: Vec<String> = d
            .ignored
            .iter()
            .map(|i| format!("{} → {}", i.pair, i.reason))
            .collect();
        let Projection::Perspective { near, .. } = d.state.scene.camera.projection else {
            panic!("perspective expected")
        };
        assert!((near - 0.25).abs() < 1e-15, "the valid pair applies");
        assert_eq!(d.state.tab, Tab::Pipeline);
        let mut expected = wvp_core::Scene::starship();
        if let Projection::Perspective { near, .. } = &mut expected.camera.projection {
            *near = 0.25;
        }
        assert_eq!(d.state.scene, expected, "only near changed");
        assert_eq!(
            d.state.display.decimals,
            crate::display::Display::MAX_DECIMALS
        );
        let all = reasons.join("\n");
        for expected in [
            "ship.position=1,2,x → “x” is not a number",
            "tab=nowhere → tab=nowhere is not a tab of the explorer",
            "wobble=3 → wobble is not a setting of the explorer",
            "novalue → expected key=value",
            // A variant needs all its fields: a lone `a` is refused, the Euler angles stay.
            "ship.rotation.quaternion.a=1 → ship.rotation.quaternion.a needs the other settings",
            "screen.width=-5 → screen.width=-5 is not accepted: expected a whole number from 0 up",
            "scale=1e999 → “1e999” is not a finite number",
        ] {
            assert!(all.contains(expected), "missing “{expected}” in:\n{all}");
        }
        // Clamped, not dropped: it applies, brought into its range.
        assert_eq!(d.clamped.len(), 1, "{:?}", d.clamped);
        assert_eq!(
            d.clamped[0].reason,
            "decimals=99 was clamped to 8 (at most 8 decimals are shown)"
        );
        let notice = describe(&d).unwrap();
        assert!(notice.contains("without 7 of its settings"), "{notice}");
        assert!(notice.contains("decimals=99 was clamped to 8"), "{notice}");
    }

    #[test]
    fn notices_speak_plainly() {
        let notice = describe(&decode("", "tab=bogus")).unwrap();
        assert!(
            notice.contains("tab=bogus is not a tab of the explorer")
                && notice.contains("opened Starship pipeline"),
            "{notice}"
        );
        let notice = describe(&decode("", "theme=pink&panel=nowhere&tab=euler")).unwrap();
        assert!(
            notice.contains("theme=pink is not system, light or dark"),
            "{notice}"
        );
        for serde_words in ["unknown variant", "unknown field", "`"] {
            assert!(!notice.contains(serde_words), "{notice}");
        }
        let notice = describe(&decode("", "scale=9")).unwrap();
        assert!(
            notice.contains("scale=9 was clamped to 3") && !notice.contains("without"),
            "{notice}"
        );
    }

    #[test]
    fn an_f32_setting_is_written_as_its_shortest_decimal() {
        let mut s = AppState::default();
        for (scale, text) in [
            (1.1_f32, "1.1"),
            (0.7, "0.7"),
            (2.35, "2.35"),
            (1.25, "1.25"),
        ] {
            s.display.scale = scale;
            assert_eq!(encode(&s), format!("scale={text}"));
            let back = roundtrip(&s);
            assert!(back.ignored.is_empty(), "{:?}", back.ignored);
            assert_eq!(back.state.display.scale.to_bits(), scale.to_bits());
        }
    }

    #[test]
    fn hostile_text_is_escaped_in_messages() {
        let d = decode("", "ti%1B%5B2Jtle=1&tab=%0Aeuler");
        for i in &d.ignored {
            assert!(!i.pair.chars().any(char::is_control), "{i:?}");
            assert!(!i.reason.chars().any(char::is_control), "{i:?}");
        }
        assert_eq!(d.ignored.len(), 2);
    }

    #[test]
    fn the_decimal_comma_round_trips_and_a_bad_one_is_named() {
        use wvp_core::format::Separator;
        let mut s = AppState::default();
        s.display.decimal = Separator::Comma;
        assert_eq!(encode(&s), "decimal=comma");
        let d = roundtrip(&s);
        assert!(d.ignored.is_empty(), "{:?}", d.ignored);
        assert_eq!(d.state, s);
        assert_eq!(
            decode("", "decimal=point").state.display.decimal,
            Separator::Point
        );
        let notice = describe(&decode("", "decimal=dot&tab=euler")).unwrap();
        assert!(
            notice.contains("decimal=dot is not point or comma"),
            "{notice}"
        );
        assert_eq!(
            decode("", "decimal=dot").state.display.decimal,
            Separator::Point
        );
        // An old link without the field still loads, with the point.
        let old: AppState = serde_json::from_str(r#"{"display": {"decimals": 3}}"#).unwrap();
        assert_eq!(old.display.decimal, Separator::Point);
    }

    #[test]
    fn the_readers_separator_is_the_default_a_link_does_not_repeat() {
        use wvp_core::format::Separator;
        let mut reader = AppState::default();
        reader.display.decimal = Separator::Comma;
        // Opened without a link: the reader's comma, and nothing to write.
        let d = decode_over("", "", &reader);
        assert_eq!(d.state.display.decimal, Separator::Comma);
        assert_eq!(encode_over(&d.state, &reader), "");
        let d = decode_over("", "tab=euler", &reader);
        assert_eq!(d.state.display.decimal, Separator::Comma);
        assert_eq!(encode_over(&d.state, &reader), "tab=euler");
        // The point chosen against the reader's language is written, and read back.
        let mut point = d.state.clone();
        point.display.decimal = Separator::Point;
        let link = encode_over(&point, &reader);
        assert_eq!(link, "decimal=point&tab=euler");
        assert_eq!(decode_over("", &link, &reader).state, point);
    }

    #[test]
    fn an_exercise_is_a_short_link_that_opens_its_tab() {
        use wvp_core::exercise::Topic;
        let d = decode("", "#ex=world_matrix&seed=3");
        assert!(d.ignored.is_empty(), "{:?}", d.ignored);
        assert_eq!(d.state.tab, Tab::Exercises);
        assert_eq!(d.state.exercises.topic, Some(Topic::WorldMatrix));
        assert_eq!(d.state.exercises.seed, 3);
        assert!(!d.state.exercises.key);
        assert_eq!(encode(&d.state), "ex=world_matrix&seed=3");
        let mut s = d.state.clone();
        s.exercises.key = true;
        s.display.theme = ThemeChoice::Dark;
        assert_eq!(encode(&s), "ex=world_matrix&seed=3&key=1&theme=dark");
        assert_eq!(roundtrip(&s).state, s);
        // Another tab stays that tab, the exercise kept for coming back.
        s.tab = Tab::Pipeline;
        assert_eq!(
            encode(&s),
            "ex=world_matrix&seed=3&key=1&tab=pipeline&theme=dark"
        );
        assert_eq!(roundtrip(&s).state, s);
        // The long form reads as well.
        let long = decode(
            "",
            "exercises.topic=projection&exercises.seed=7&tab=exercises",
        );
        assert_eq!(long.state.exercises.topic, Some(Topic::Projection));
        assert_eq!(encode(&long.state), "ex=projection&seed=7");
    }

    #[test]
    fn an_unknown_topic_is_reported_and_the_tab_still_opens() {
        let d = decode("", "ex=world_matrx&seed=3");
        assert_eq!(d.state.tab, Tab::Exercises);
        assert_eq!(d.state.exercises.topic, None);
        let notice = describe(&d).unwrap();
        assert!(
            notice.contains("ex=world_matrx is not quaternion_algebra, axis_angle"),
            "{notice}"
        );
        let d = decode("", "ex=clip_planes&seed=-2");
        assert!(
            describe(&d).unwrap().contains("seed=-2 is not accepted"),
            "{:?}",
            d.ignored
        );
    }

    #[test]
    fn escaping_round_trips_any_text() {
        for s in ["a b&c=d#e%f", "ünïcödé → ∞", "", "%%%", "%zz"] {
            assert_eq!(unescape(&escape(s)), s, "{s}");
        }
    }
}
