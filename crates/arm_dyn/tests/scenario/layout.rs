//! The scenario file layout through the public API of `arm_dyn::scenario::value_de`
//! (`from_value` with a `Layout`: key paths in errors, tagged tables, flattened fields) and
//! `arm_dyn::scenario::value_ser` (`to_node` / `to_value` write the same layout back), on
//! small schemas of their own (one law also on the scenario's own `LAYOUT`).

use arm_dyn::scenario::value_de::{from_value, Layout, PathError};
use arm_dyn::scenario::value_ser::{to_node, to_value, Node};
use arm_dyn::scenario::{part_from_value, LAYOUT};
use arm_dyn::sim::config::Limits;
use serde::{Deserialize, Serialize};
use toml::Value;

fn table(text: &str) -> Value {
    Value::Table(toml::from_str(text).expect("valid TOML"))
}

// ------------------------------------------------------------ key paths, tagged tables

#[derive(Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
struct Doc {
    a: [f64; 2],
    #[serde(default)]
    items: Vec<Item>,
    shape: Option<Shape>,
}

#[derive(Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
struct Item {
    x: u32,
}

#[derive(Debug, Deserialize, PartialEq)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
enum Shape {
    Disk { radius: f64 },
    Point,
}

static DOC_LAYOUT: Layout = Layout {
    tags: &[("Shape", "kind", None)],
    flatten: &[],
};

fn parse(s: &str) -> Result<Doc, PathError> {
    from_value(&table(s), &DOC_LAYOUT)
}

#[test]
fn integers_read_as_floats_and_a_tag_or_a_plain_string_picks_the_variant() {
    let d = parse("a = [1, 2.5]\nshape = { kind = \"disk\", radius = 2 }").unwrap();
    assert_eq!(d.a, [1.0, 2.5]);
    assert_eq!(d.shape, Some(Shape::Disk { radius: 2.0 }));
    let d = parse("a = [1, 2]\nshape = \"point\"").unwrap();
    assert_eq!(d.shape, Some(Shape::Point));
    assert_eq!(d.items, Vec::new());
}

#[test]
fn every_error_names_the_key_path_of_the_offending_value() {
    let e = parse("a = [1, 2]\n[[items]]\nx = 1\n[[items]]\nx = -3").unwrap_err();
    assert_eq!(e.path_string(), "items[1].x");
    let e = parse("a = [1, 2, 3]").unwrap_err();
    assert_eq!(e.path_string(), "a");
    assert!(e.message.contains("length"), "{e}");
    let e = parse("a = [1, \"x\"]").unwrap_err();
    assert_eq!(e.path_string(), "a[1]");
    let e = parse("b = 1\na = [1, 2]").unwrap_err();
    assert_eq!(e.path_string(), "b");
    assert!(e.message.contains("unknown key `b`"), "{e}");
    let e = parse("items = []").unwrap_err();
    assert_eq!(e.path_string(), "a");
    assert!(e.message.contains("missing"), "{e}");
    let e = parse("a = [1, 2]\nshape = { kind = \"disc\", radius = 2 }").unwrap_err();
    assert_eq!(e.path_string(), "shape.kind");
    assert!(e.message.contains("\"disk\""), "{e}");
    let e = parse("a = [1, 2]\nshape = { kind = \"disk\", radius = \"big\" }").unwrap_err();
    assert_eq!(e.path_string(), "shape.radius");
    let e = parse("a = [1, 2]\nshape = { kind = \"disk\", r = 1 }").unwrap_err();
    assert_eq!(e.path_string(), "shape.r");
    let e = parse("a = [1, 2]\nshape = { radius = 1 }").unwrap_err();
    assert_eq!(e.path_string(), "shape.kind");
    let e = parse("a = [1, 2]\nshape = { kind = \"point\", radius = 1 }").unwrap_err();
    assert_eq!(e.path_string(), "shape.radius");
}

#[test]
fn the_error_display_is_the_path_then_the_message() {
    let e = parse("a = [1, 2]\n[[items]]\nx = \"one\"").unwrap_err();
    assert_eq!(e.to_string(), format!("items[0].x: {}", e.message));
    let e: PathError = from_value(&Value::Integer(1), &DOC_LAYOUT)
        .map(|_: Doc| ())
        .unwrap_err();
    assert_eq!(e.path_string(), "");
    assert_eq!(e.to_string(), e.message);
}

// ------------------------------------------------------------------ flattened fields

/// A scene: bodies whose shape keys sit beside their own (`center`, `name`), and settings
/// whose filter keys sit directly in `[settings]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Scene {
    #[serde(default)]
    bodies: Vec<Body>,
    #[serde(default)]
    settings: Settings,
    #[serde(default)]
    kind: Kind,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Body {
    center: [f64; 2],
    /// Flattened: `outline = "circle"` and `radius` sit in the body's table.
    outline: Outline,
    #[serde(default)]
    name: Option<String>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
enum Outline {
    Circle {
        radius: f64,
    },
    Square {
        half: f64,
        #[serde(default)]
        angle: f64,
    },
    Dot,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct Settings {
    rate: f64,
    /// Flattened (a struct): `cutoff`, `order` sit in `[settings]`.
    filter: Filter,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct Filter {
    cutoff: Option<f64>,
    order: u32,
}

/// A tagged enum whose newtype variant holds a struct with a flattened field.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
enum Kind {
    #[default]
    Plain,
    Tuned(Tuned),
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Tuned {
    gain: f64,
    filter: Filter,
}

static SCENE_LAYOUT: Layout = Layout {
    tags: &[
        ("Outline", "outline", Some("circle")),
        ("Kind", "kind", None),
    ],
    flatten: &[
        ("Body", "outline"),
        ("Settings", "filter"),
        ("Tuned", "filter"),
    ],
};

fn scene(text: &str) -> Result<Scene, PathError> {
    from_value(&table(text), &SCENE_LAYOUT)
}

#[test]
fn a_flattened_fields_keys_are_read_from_the_parent_table() {
    let s = scene(
        "[[bodies]]\ncenter = [1, 2]\noutline = \"square\"\nhalf = 0.5\nname = \"b\"\n\
         [settings]\nrate = 100\ncutoff = 5\norder = 2",
    )
    .unwrap();
    assert_eq!(
        s.bodies,
        [Body {
            center: [1.0, 2.0],
            outline: Outline::Square {
                half: 0.5,
                angle: 0.0
            },
            name: Some("b".to_owned()),
        }]
    );
    assert_eq!(
        s.settings,
        Settings {
            rate: 100.0,
            filter: Filter {
                cutoff: Some(5.0),
                order: 2
            },
        }
    );
}

#[test]
fn errors_inside_a_flattened_field_keep_the_parents_path() {
    let body = "[[bodies]]\ncenter = [0, 0]\nradius = 1\n[[bodies]]\ncenter = [0, 0]\n";
    let e = scene(&format!("{body}radius = \"big\"")).unwrap_err();
    assert_eq!(e.path_string(), "bodies[1].radius");
    let e = scene(&format!("{body}outline = \"square\"\nhalf = 1\nangle = []")).unwrap_err();
    assert_eq!(e.path_string(), "bodies[1].angle");
    let e = scene(&format!("{body}outline = \"square\"")).unwrap_err();
    assert_eq!(e.path_string(), "bodies[1].half");
    assert!(e.message.contains("missing"), "{e}");
    let e = scene("[settings]\nrate = 1\norder = -1").unwrap_err();
    assert_eq!(e.path_string(), "settings.order");
    // the parent's own keys keep their own paths
    let e = scene("[[bodies]]\ncenter = [0]\nradius = 1").unwrap_err();
    assert_eq!(e.path_string(), "bodies[0].center");
}

#[test]
fn a_key_neither_of_the_parent_nor_of_the_flattened_field_is_an_error() {
    let e = scene("[[bodies]]\ncenter = [0, 0]\nradius = 1\ncolour = \"red\"").unwrap_err();
    assert_eq!(e.path_string(), "bodies[0].colour");
    assert!(e.message.contains("unknown key `colour`"), "{e}");
    let e = scene("[settings]\nrate = 1\ncutof = 5").unwrap_err();
    assert_eq!(e.path_string(), "settings.cutof");
    assert!(e.message.contains("unknown key `cutof`"), "{e}");
    // a unit variant takes no key besides its tag, the parent's own keys excepted
    let e = scene("[[bodies]]\ncenter = [0, 0]\noutline = \"dot\"\nradius = 1").unwrap_err();
    assert_eq!(e.path_string(), "bodies[0].radius");
    let s = scene("[[bodies]]\ncenter = [0, 0]\noutline = \"dot\"\nname = \"d\"").unwrap();
    assert_eq!(s.bodies[0].outline, Outline::Dot);
    // the flattened field's name is no key of the file
    let e = scene("[settings]\nrate = 1\nfilter = { order = 1 }").unwrap_err();
    assert_eq!(e.path_string(), "settings.filter");
}

#[test]
fn a_tag_inside_a_flattened_enum_picks_the_variant_and_errors_name_the_tag_key() {
    let s =
        scene("[[bodies]]\ncenter = [0, 0]\noutline = \"square\"\nhalf = 2\nangle = 0.5").unwrap();
    assert_eq!(
        s.bodies[0].outline,
        Outline::Square {
            half: 2.0,
            angle: 0.5
        }
    );
    let e = scene("[[bodies]]\ncenter = [0, 0]\noutline = \"hexagon\"").unwrap_err();
    assert_eq!(e.path_string(), "bodies[0].outline");
    assert!(e.message.contains("\"square\""), "{e}");
    let e = scene("[[bodies]]\ncenter = [0, 0]\noutline = 3").unwrap_err();
    assert_eq!(e.path_string(), "bodies[0].outline");
}

#[test]
fn an_absent_tag_with_a_default_variant_reads_as_that_variant() {
    let s = scene("[[bodies]]\ncenter = [0, 0]\nradius = 0.25").unwrap();
    assert_eq!(s.bodies[0].outline, Outline::Circle { radius: 0.25 });
    // the default variant's own keys are still checked, with the parent's path
    let e = scene("[[bodies]]\ncenter = [0, 0]\nhalf = 1").unwrap_err();
    assert_eq!(e.path_string(), "bodies[0].half");
    let e = scene("[[bodies]]\ncenter = [0, 0]").unwrap_err();
    assert_eq!(e.path_string(), "bodies[0].radius");
    // without a default the tag is required
    let e = scene("kind = { gain = 1 }").unwrap_err();
    assert_eq!(e.path_string(), "kind.kind");
    assert!(e.message.contains("missing"), "{e}");
}

#[test]
fn the_tag_of_a_newtype_variant_stays_out_of_its_flattened_field() {
    let s = scene("kind = { kind = \"tuned\", gain = 2, order = 3 }").unwrap();
    assert_eq!(
        s.kind,
        Kind::Tuned(Tuned {
            gain: 2.0,
            filter: Filter {
                cutoff: None,
                order: 3
            },
        })
    );
    let e = scene("kind = { kind = \"tuned\", gain = 2, oder = 3 }").unwrap_err();
    assert_eq!(e.path_string(), "kind.oder");
    assert_eq!(scene("kind = \"plain\"").unwrap().kind, Kind::Plain);
}

// ------------------------------------------------------------------------ writing back

fn sample_scene() -> Scene {
    Scene {
        bodies: vec![
            Body {
                center: [0.5, -1.0],
                outline: Outline::Square {
                    half: 0.25,
                    angle: 0.1,
                },
                name: Some("box".to_owned()),
            },
            Body {
                center: [0.0, 1.5],
                outline: Outline::Circle { radius: 0.2 },
                name: None,
            },
            Body {
                center: [2.0, 0.0],
                outline: Outline::Dot,
                name: None,
            },
        ],
        settings: Settings {
            rate: 1000.0,
            filter: Filter {
                cutoff: Some(30.0),
                order: 2,
            },
        },
        kind: Kind::Tuned(Tuned {
            gain: 1.5,
            filter: Filter {
                cutoff: None,
                order: 1,
            },
        }),
    }
}

fn entry<'a>(node: &'a Node, key: &str) -> &'a Node {
    let Node::Map(entries) = node else {
        panic!("not a map: {node:?}")
    };
    entries
        .iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v)
        .unwrap_or_else(|| panic!("no key `{key}` in {entries:?}"))
}

fn keys(node: &Node) -> Vec<&str> {
    let Node::Map(entries) = node else {
        panic!("not a map: {node:?}")
    };
    entries.iter().map(|(k, _)| k.as_str()).collect()
}

#[test]
fn a_tagged_enum_is_written_as_its_variants_table_with_the_tag_key_first() {
    let node = to_node(&sample_scene(), &SCENE_LAYOUT).unwrap();
    let kind = entry(&node, "kind");
    assert_eq!(keys(kind), ["kind", "gain", "cutoff", "order"]);
    assert_eq!(entry(kind, "kind"), &Node::Str("tuned".to_owned()));
    // a unit variant of an enum with a tag is its name under the tag key, in the parent
    let bodies = entry(&node, "bodies");
    let Node::Seq(bodies) = bodies else {
        panic!("bodies: {bodies:?}")
    };
    assert_eq!(entry(&bodies[2], "outline"), &Node::Str("dot".to_owned()));
    // a unit variant on its own is a plain string
    assert_eq!(
        to_node(&Kind::Plain, &SCENE_LAYOUT).unwrap(),
        Node::Str("plain".to_owned())
    );
}

#[test]
fn a_flattened_fields_keys_are_merged_into_the_parent_in_field_order() {
    let node = to_node(&sample_scene(), &SCENE_LAYOUT).unwrap();
    let Node::Seq(bodies) = entry(&node, "bodies") else {
        panic!("bodies")
    };
    assert_eq!(
        keys(&bodies[0]),
        ["center", "outline", "half", "angle", "name"]
    );
    assert_eq!(
        entry(&bodies[0], "outline"),
        &Node::Str("square".to_owned())
    );
    assert_eq!(entry(&bodies[0], "half"), &Node::Float(0.25));
    assert_eq!(keys(&bodies[1]), ["center", "outline", "radius", "name"]);
    assert_eq!(keys(&bodies[2]), ["center", "outline", "name"]);
    let settings = entry(&node, "settings");
    assert_eq!(keys(settings), ["rate", "cutoff", "order"]);
    assert_eq!(entry(settings, "order"), &Node::Int(2));
}

#[test]
fn none_fields_stay_in_the_node_tree_but_are_left_out_of_toml() {
    let s = sample_scene();
    let node = to_node(&s, &SCENE_LAYOUT).unwrap();
    let Node::Seq(bodies) = entry(&node, "bodies") else {
        panic!("bodies")
    };
    assert_eq!(entry(&bodies[1], "name"), &Node::None);
    assert_eq!(entry(entry(&node, "kind"), "cutoff"), &Node::None);

    let v = to_value(&s, &SCENE_LAYOUT).unwrap().expect("a table");
    let body = &v["bodies"][1];
    assert!(body.get("name").is_none(), "{body:?}");
    assert!(v["kind"].get("cutoff").is_none(), "{v:?}");
    assert_eq!(v["bodies"][0]["name"].as_str(), Some("box"));
    assert_eq!(v["settings"]["cutoff"].as_float(), Some(30.0));
    // a value that is itself None writes nothing
    assert_eq!(to_value(&None::<f64>, &SCENE_LAYOUT).unwrap(), None);
}

#[test]
fn toml_refuses_what_it_cannot_hold_while_the_node_tree_keeps_it() {
    assert_eq!(
        to_node(&u64::MAX, &SCENE_LAYOUT).unwrap(),
        Node::UInt(u64::MAX)
    );
    assert!(to_value(&u64::MAX, &SCENE_LAYOUT).is_err());
    assert_eq!(
        to_node(&(i64::MAX as u64), &SCENE_LAYOUT).unwrap(),
        Node::Int(i64::MAX)
    );
    let holes = vec![Some(1.0), None];
    assert_eq!(
        to_node(&holes, &SCENE_LAYOUT).unwrap(),
        Node::Seq(vec![Node::Float(1.0), Node::None])
    );
    assert!(to_value(&holes, &SCENE_LAYOUT).is_err());
}

#[test]
fn reading_back_what_was_written_gives_the_same_value() {
    let s = sample_scene();
    let v = to_value(&s, &SCENE_LAYOUT).unwrap().expect("a table");
    let back: Scene = from_value(&v, &SCENE_LAYOUT).unwrap();
    assert_eq!(back, s);
    // and through TOML text
    let text = toml::to_string(&v).unwrap();
    let back: Scene = from_value(&table(&text), &SCENE_LAYOUT).unwrap();
    assert_eq!(back, s);
    // the defaults, an empty list and a unit variant included
    let plain = Scene {
        bodies: Vec::new(),
        settings: Settings::default(),
        kind: Kind::Plain,
    };
    let v = to_value(&plain, &SCENE_LAYOUT).unwrap().expect("a table");
    assert_eq!(from_value::<Scene>(&v, &SCENE_LAYOUT).unwrap(), plain);
}

#[test]
fn a_unit_variant_in_a_flattened_field_is_written_as_its_tag_key_in_the_parent() {
    let node = to_node(&sample_scene(), &SCENE_LAYOUT).unwrap();
    let Node::Seq(bodies) = entry(&node, "bodies") else {
        panic!("bodies")
    };
    assert_eq!(keys(&bodies[2]), ["center", "outline", "name"]);
    assert_eq!(entry(&bodies[2], "outline"), &Node::Str("dot".to_owned()));
    // the scenario schema's case: an inelastic stop beside the joint limit's range
    let limits: Limits = part_from_value(
        &table("q2 = { min = -2.6, max = 2.6, stop = \"inelastic\" }"),
        "limits",
    )
    .unwrap();
    let v = to_value(&limits, &LAYOUT).unwrap().expect("a table");
    assert_eq!(v["q2"]["stop"].as_str(), Some("inelastic"), "{v:?}");
    assert_eq!(v["q2"]["min"].as_float(), Some(-2.6), "{v:?}");
    assert_eq!(part_from_value::<Limits>(&v, "limits").unwrap(), limits);
}
