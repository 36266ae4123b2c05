//! Fuzz targets for every reader of outside bytes in bugsim.
//!
//! Entry points: [`TARGETS`] (one [`Target`] per parser, each a plain
//! `fn(&[u8])` that must never panic, whatever the bytes), [`target`] (one by
//! name) and [`mutate::Mutator`] (the seeded mutator of the stable runner).
//! Two engines drive the same functions: libFuzzer through cargo-fuzz for the
//! long runs (`libfuzzer/`, `cargo xtask fuzz`), and this crate's binary for
//! CI's short, deterministic run (`cargo test --workspace --test short_fuzz -- --runs 10000`).
//! Seed inputs live in `fuzz/corpus/<name>/`.

extern crate alloc;

pub mod mutate;
pub mod runner;
pub mod targets;

/// One fuzz target: a parser fed arbitrary bytes.
#[derive(Debug, Clone, Copy)]
pub struct Target {
    /// The name: cargo-fuzz target, corpus folder and `--target` value.
    pub name: &'static str,
    /// What it reads, for the report.
    pub reads: &'static str,
    /// Runs one input; a panic is a crash.
    pub run: fn(&[u8]),
    /// Longest input the mutator builds (libFuzzer's `-max_len`), in bytes.
    pub max_len: usize,
    /// Tokens of the format the mutator splices in.
    pub dictionary: &'static [&'static str],
}

/// Tokens every text format meets: numbers at the edges of `f64`, `u32` and
/// `usize`, and the separators of lines and lists.
const NUMBERS: &[&str] = &[
    "0",
    "-0",
    "1",
    "-1",
    "0.5",
    "1e308",
    "-1e308",
    "1e-308",
    "5e-324",
    "1e309",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "4294967295",
    "4294967296",
    "18446744073709551615",
    "18446744073709551616",
    "9007199254740993",
    "65536",
    "100000",
    "100001",
    "8192",
    "8193",
    "\n",
    "\r\n",
    " ",
    ",",
    "#",
];

const JSON: &[&str] = &[
    "{",
    "}",
    "[",
    "]",
    ":",
    "\"",
    "null",
    "true",
    "false",
    "\"type\":\"scan\"",
    "\"type\":\"pose\"",
    "\"type\":\"hello\"",
    "\"version\":1",
    "\"goal\":[1e307,200]",
    "\"start\":[10,10,0]",
    "\"pose\":[0,0,0]",
    "\"angle_min\":-1.5",
    "\"angle_increment\":0.01",
    "\"ranges\":[1,null,2]",
    "\"max_range\":5",
    "\"time\":1",
];

/// Every target, in the order the runners take them.
pub const TARGETS: &[Target] = &[
    Target {
        name: "image_map",
        reads: "PNG/JPEG/BMP/GIF/PNM map pictures through the side limit",
        run: targets::image_map,
        max_len: 16 * 1024,
        dictionary: &[
            "IHDR", "IDAT", "IEND", "PLTE", "tRNS", "P5", "P2", "P6", "BM", "GIF89a", "255",
        ],
    },
    Target {
        name: "movingai_map",
        reads: "Moving AI .map grids",
        run: targets::movingai_map,
        max_len: 8 * 1024,
        dictionary: &[
            "type octile",
            "height",
            "width",
            "map",
            ".",
            "@",
            "T",
            "G",
            "S",
            "W",
            "O",
        ],
    },
    Target {
        name: "movingai_scen",
        reads: "Moving AI .scen problem lists",
        run: targets::movingai_scen,
        max_len: 8 * 1024,
        dictionary: &["version 1", "version 1.0", "\t", "a.map", "../a.map"],
    },
    Target {
        name: "ros_map",
        reads: "ROS map_server YAML + image, through bug-core's public readers",
        run: targets::ros_map,
        max_len: 16 * 1024,
        dictionary: &[
            "image: m.pgm",
            "resolution:",
            "origin: [",
            "negate:",
            "occupied_thresh:",
            "free_thresh:",
            "mode: raw",
            "mode: scale",
            "\0",
            "P5\n",
            "- ",
            "&a",
            "*a",
            "!!",
        ],
    },
    Target {
        name: "scan_carmen",
        reads: "CARMEN logs (FLASER, ROBOTLASER1, ODOM, PARAM)",
        run: targets::scan_carmen,
        max_len: 16 * 1024,
        dictionary: &[
            "FLASER",
            "RLASER",
            "ROBOTLASER1",
            "RAWLASER1",
            "ODOM",
            "PARAM robot_front_laser_max",
            "nohost",
        ],
    },
    Target {
        name: "scan_jsonl",
        reads: "JSON Lines scan logs (the HIL transcript format)",
        run: targets::scan_jsonl,
        max_len: 16 * 1024,
        dictionary: JSON,
    },
    Target {
        name: "scan_csv",
        reads: "CSV scan logs",
        run: targets::scan_csv,
        max_len: 16 * 1024,
        dictionary: &["x,y,theta,angle_min,angle_increment,r0", ",,", ",nan", ",inf"],
    },
    Target {
        name: "params_toml",
        reads: "TOML parameter files (--params), validated, then a pilot built from them",
        run: targets::params_toml,
        max_len: 4 * 1024,
        dictionary: &[
            "=",
            "[",
            "]",
            "step",
            "sensor_range",
            "tentacle_spacing",
            "tentacle_length",
            "car_length",
        ],
    },
    Target {
        name: "web_scenario",
        reads: "the GUI's scenario files (Document::from_json), saved and read back",
        run: targets::web_scenario,
        max_len: 16 * 1024,
        dictionary: &[
            "\"format\":\"bugsim-scenario\"",
            "\"version\":1",
            "\"map\":",
            "\"rows\":[\"#.\",\"..\"]",
            "\"width\":2",
            "\"height\":2",
            "\"png_base64\":\"",
            "\"cell_size\":",
            "\"origin\":[0,0]",
            "\"algorithm\":\"arc-bug\"",
            "\"params\":{",
            "\"marks\":[",
            "\"theta_deg\":",
        ],
    },
    Target {
        name: "web_ros_map",
        reads: "the GUI's ROS map decoder (YAML text + image bytes)",
        run: targets::web_ros_map,
        max_len: 16 * 1024,
        dictionary: &[
            "image: m.pgm",
            "resolution:",
            "origin: [",
            "negate:",
            "mode: raw",
            "\0",
            "P5\n",
        ],
    },
    Target {
        name: "hil_protocol",
        reads: "HIL protocol lines, one session per input",
        run: targets::hil_protocol,
        max_len: 16 * 1024,
        dictionary: JSON,
    },
];

/// The target called `name`.
pub fn target(name: &str) -> Option<&'static Target> {
    TARGETS.iter().find(|t| t.name == name)
}

/// The tokens the mutator splices into `t`'s inputs: its own and [`NUMBERS`].
pub fn tokens(t: &Target) -> impl Iterator<Item = &'static str> {
    t.dictionary.iter().chain(NUMBERS).copied()
}
