//! A scene that does not parse names the JSON path of the value at fault, with line and column,
//! and quotes the input's keys with their control characters escaped.

use wvp_core::{Scene, SceneError};

fn starship() -> String {
    Scene::starship().to_json()
}

fn parse_error(text: &str) -> SceneError {
    match Scene::from_json(text) {
        Err(e) => e,
        Ok(_) => panic!("parsed: {text}"),
    }
}

/// (path, line, column, message) of a parse error.
fn parts(e: &SceneError) -> (&str, usize, usize, &str) {
    match e {
        SceneError::Parse {
            path,
            line,
            column,
            message,
        } => (path, *line, *column, message),
        other => panic!("not a parse error: {other:?}"),
    }
}

#[test]
fn a_string_for_a_number_names_its_path_line_and_column() {
    let text = starship().replacen("-5.0", "\"abc\"", 1);
    let e = parse_error(&text);
    let (path, line, column, message) = parts(&e);
    assert_eq!(path, "ship.position[2]");
    assert_eq!(e.field().as_deref(), Some("ship.position[2]"));
    let quoted = text.lines().nth(line - 1).unwrap();
    assert!(
        quoted[..column].ends_with("\"abc\""),
        "{quoted:?} at {column}"
    );
    assert_eq!(message, "expected a number, found the string \"abc\"");
    assert_eq!(
        e.to_string(),
        format!(
            "ship.position[2]: expected a number, found the string \"abc\" at line {line} column {column}"
        )
    );
}

#[test]
fn fields_and_objects_are_named() {
    let e = parse_error(&starship().replace("\"near\"", "\"nearr\""));
    assert_eq!(parts(&e).0, "camera.projection.perspective.nearr");
    assert!(
        parts(&e).3.starts_with(
            "there is no field \"nearr\" here; the fields are fov_y_deg, aspect, near, far"
        ),
        "{e}"
    );
    // The page's `setScene('{"ship": 1}')` gets the field.
    let e = parse_error("{\"ship\": 1}");
    assert_eq!(e.field().as_deref(), Some("ship"));
    assert!(
        e.to_string()
            .starts_with("ship: expected an object, found the number 1 at"),
        "{e}"
    );
    let e = parse_error(&starship().replace(",\n        \"far\": 9.5", ""));
    assert_eq!(parts(&e).0, "camera.projection.perspective");
    assert_eq!(parts(&e).3, "the field \"far\" is missing");
    let e = parse_error(&starship().replacen("\"width\": 960", "\"width\": -960", 1));
    assert!(
        e.to_string().starts_with(
            "screen.width: expected a whole number from 0 to 4294967295, found the number -960 at"
        ),
        "{e}"
    );
    let e = parse_error(&starship().replacen("\"near\": 0.5", "\"near\": 1e999", 1));
    assert!(
        e.to_string()
            .starts_with("camera.projection.perspective.near: invalid JSON: number out of range"),
        "{e}"
    );
    let e = parse_error(&starship().replacen("-5.0", "-5.0, 4", 1));
    assert_eq!(parts(&e).0, "ship.position");
    assert!(
        parts(&e)
            .3
            .contains("the list is longer than the field takes"),
        "{e}"
    );
}

#[test]
fn the_document_itself_has_no_path() {
    for text in ["", "{", "[]", "{} x"] {
        let e = parse_error(text);
        assert_eq!(parts(&e).0, "", "{text:?}: {e}");
        assert_eq!(e.field(), None);
        assert!(e.to_string().starts_with("the top level: "), "{e}");
    }
    let e = parse_error(&format!("{} x", starship()));
    assert!(
        e.to_string()
            .starts_with("the top level: invalid JSON: trailing characters"),
        "{e}"
    );
}

#[test]
fn keys_and_variants_are_quoted_with_controls_escaped() {
    // Before: the decoded key's real line break and escape in the core's message.
    let e = parse_error(&starship().replacen("\"width\"", "\"wid\\nth\\u001b[2J\"", 1));
    let text = e.to_string();
    assert!(
        text.starts_with(
            "screen.wid\\nth\\u{1b}[2J: there is no field \"wid\\nth\\u{1b}[2J\" here; the fields are width"
        ),
        "{text:?}"
    );
    assert!(!text.chars().any(char::is_control), "{text:?}");
    assert!(!e.field().unwrap().chars().any(char::is_control));
    let e = parse_error(&starship().replacen("\"perspective\"", "\"persp\\u202eective\\r\"", 1));
    let text = e.to_string();
    assert!(
        text.contains(
            "camera.projection: \"persp\\u{202e}ective\\r\" is not one of perspective or parallel"
        ),
        "{text:?}"
    );
    assert!(
        !text.contains('\u{202e}') && !text.contains('\r'),
        "{text:?}"
    );
    // A long key is cut in the path; the message quotes it whole.
    let long = "k".repeat(50);
    let e = parse_error(&starship().replacen("\"width\"", &format!("\"{long}\""), 1));
    assert_eq!(parts(&e).0, format!("screen.{}…", "k".repeat(40)));
}

#[test]
fn paths_go_through_variants_and_lists() {
    let mut scene = Scene::starship();
    scene.ship.rotation = scene.ship.rotation.as_quaternion();
    let text = scene.to_json();
    let at = text.find("\"c\": ").unwrap() + 5;
    let end = at + text[at..].find([',', '\n']).unwrap();
    let text = format!("{}true{}", &text[..at], &text[end..]);
    assert_eq!(
        parse_error(&text).field().as_deref(),
        Some("ship.rotation.quaternion.c")
    );
    let text = starship().replacen("\"B\"", "7", 1);
    assert_eq!(
        parse_error(&text).field().as_deref(),
        Some("model.vertices[1].name")
    );
}

#[test]
fn serde_is_put_in_plain_words() {
    let words = |text: &str| parts(&parse_error(text)).3.to_string();
    // The page's notice for a dropped file (tests/browser).
    let e = parse_error("{\"ship\": {\"position\": [1, 1, 1]}}");
    assert!(
        e.to_string()
            .starts_with("ship: the field \"rotation\" is missing at line 1 column "),
        "{e}"
    );
    // Before: "unknown variant `bogus`, expected `negative_one_to_one` or `zero_to_one`".
    assert_eq!(
        words(&starship().replacen("\"negative_one_to_one\"", "\"bogus\"", 1)),
        "\"bogus\" is not one of negative_one_to_one or zero_to_one"
    );
    // Before: "invalid JSON: expected value", although the text is JSON.
    assert_eq!(
        words(&starship().replacen("\"negative_one_to_one\"", "1", 1)),
        "expected a name in quotes (or, for a kind with fields, an object)"
    );
    assert_eq!(
        words(&starship().replacen("[\n      3.0,", "[", 1)),
        "expected a list of 3 elements, found a list of 2 elements"
    );
    assert_eq!(
        words("{\"model\": {\"vertices\": {}}}"),
        "expected a list, found an object"
    );
    assert_eq!(
        words("{\"model\": {\"vertices\": [true]}}"),
        "expected an object, found true"
    );
    assert_eq!(
        words(&starship().replacen("\"width\": 960", "\"width\": 9.5", 1)),
        "expected a whole number from 0 to 4294967295, found the number 9.5"
    );
}
