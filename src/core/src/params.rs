//! The planet's parameters: plain data with named defaults, ranges and documented effects.
//!
//! Every key of the original's panel (as `MODEL.md`, the original program stated as
//! math, gives them) with the original's default and range, plus the keys of this re-make
//! (`octaves`, `segments`, `sphere`, `normals`, `time`, `seed`). Parameters enter through [`Params::set`] (one `key=value`), a TOML
//! table ([`Params::apply_toml`]) or a preset, and are checked once by
//! [`Params::validate`]; generators are pure functions of a validated `Params`.

use crate::error::ParamError;
use crate::keyword::keyword_enum;
use crate::shell::{Shell, ShellSet};
use std::fmt;
use std::str::FromStr;

/// An sRGB colour as the original's colour pickers held it, written `"#rrggbb"`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Color(pub [u8; 3]);

impl Color {
    /// The colour's sRGB-encoded components in 0..1.
    pub fn srgb(self) -> [f32; 3] {
        self.0.map(|c| c as f32 / 255.0)
    }
}

impl fmt::Display for Color {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [r, g, b] = self.0;
        write!(f, "#{r:02x}{g:02x}{b:02x}")
    }
}

impl FromStr for Color {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let hex = s.strip_prefix('#').unwrap_or("");
        if hex.len() != 6 || !hex.bytes().all(|b| b.is_ascii_hexdigit()) {
            return Err("a colour written \"#rrggbb\" (six hex digits)".into());
        }
        let byte = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).unwrap();
        Ok(Color([byte(0), byte(2), byte(4)]))
    }
}

/// The base sphere every shell is displaced from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SphereKind {
    /// The original's UV sphere (Three.js `SphereGeometry`): `segments` x `segments`,
    /// a duplicated seam column and a row of coincident vertices at each pole.
    Uv,
    /// A geodesic (subdivided icosahedron) sphere with about as many vertices, no poles and
    /// no seam.
    Ico,
}

/// How the exported shells get their vertex normals.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NormalMethod {
    /// The exact normal of the displaced surface, from the noise's analytic gradient.
    Analytic,
    /// Angle-weighted average of the face normals around each welded position.
    Average,
    /// One normal per triangle: the look of the original's derivative shading.
    Flat,
}

/// Which octave loop of the original shapes the ground (`MODEL.md`, "Ground").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Octaves {
    /// `sum_k (1/k) S3((s/k) p + o)`: the loop as it was when the paper's figures were
    /// made (before commit 9913e5f of the original): octaves get broader, the continents
    /// smooth, as every figure shows.
    Figures,
    /// `sum_k (1/k) S3(s k p + o)`: the loop printed in the paper (Kod 1) and the final
    /// shader: octaves get finer, the ground rugged.
    Listing,
}

/// The ground's colours: the paper's bands (earth), or one grey dimmed by the same colour
/// noise (grey: a moon's).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Palette {
    Earth,
    Grey,
}

/// What the ground is: rock (the paper's: displaced by the noise, coloured by height) or
/// gas (a giant's cloud deck: no relief, no sea, coloured by latitude bands and storms).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Surface {
    Rock,
    Gas,
}

/// Whether an optional shell is built: on (the paper's planet has every shell) or off (in
/// no export, render or frame).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Switch {
    On,
    Off,
}

keyword_enum!(SphereKind { Uv = "uv", Ico = "ico" });
keyword_enum!(Switch { On = "on", Off = "off" });
keyword_enum!(Palette { Earth = "earth", Grey = "grey" });
keyword_enum!(Surface { Rock = "rock", Gas = "gas" });
keyword_enum!(Octaves { Figures = "figures", Listing = "listing" });
keyword_enum!(NormalMethod { Analytic = "analytic", Average = "average", Flat = "flat" });

/// What kind of value a parameter holds: how it is parsed, checked and edited.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamKind {
    /// A finite number (f32), with a range.
    Number,
    /// A whole number (u32), with a range.
    Integer,
    /// A colour `"#rrggbb"`.
    Color,
    /// One of these names.
    Keyword(&'static [&'static str]),
}

/// A value type a parameter can hold.
pub trait ParamValue: Sized + fmt::Display {
    const KIND: ParamKind;
    /// Parses a command-line or config value; the error says what is allowed.
    fn parse_value(s: &str) -> Result<Self, String>;
    /// The value as a number, for range checks (`None` for colours and keywords).
    fn as_number(&self) -> Option<f64>;
    /// The value as TOML.
    fn to_toml(&self) -> toml::Value;
}

impl ParamValue for f32 {
    const KIND: ParamKind = ParamKind::Number;
    fn parse_value(s: &str) -> Result<Self, String> {
        match s.trim().parse::<f32>() {
            Ok(v) if v.is_finite() => Ok(v),
            Ok(_) => Err("a finite number".into()),
            Err(_) => Err("a number".into()),
        }
    }
    fn as_number(&self) -> Option<f64> {
        Some(*self as f64)
    }
    fn to_toml(&self) -> toml::Value {
        // Through the shortest decimal that round-trips to this f32, so files read well.
        toml::Value::Float(self.to_string().parse::<f64>().unwrap())
    }
}

impl ParamValue for u32 {
    const KIND: ParamKind = ParamKind::Integer;
    fn parse_value(s: &str) -> Result<Self, String> {
        s.trim()
            .parse::<u32>()
            .map_err(|_| "a whole number".to_string())
    }
    fn as_number(&self) -> Option<f64> {
        Some(*self as f64)
    }
    fn to_toml(&self) -> toml::Value {
        toml::Value::Integer(*self as i64)
    }
}

macro_rules! text_param {
    ($t:ty, $kind:expr) => {
        impl ParamValue for $t {
            const KIND: ParamKind = $kind;
            fn parse_value(s: &str) -> Result<Self, String> {
                s.trim().parse()
            }
            fn as_number(&self) -> Option<f64> {
                None
            }
            fn to_toml(&self) -> toml::Value {
                toml::Value::String(self.to_string())
            }
        }
    };
}
text_param!(Color, ParamKind::Color);
text_param!(SphereKind, ParamKind::Keyword(SphereKind::NAMES));
text_param!(NormalMethod, ParamKind::Keyword(NormalMethod::NAMES));
text_param!(Octaves, ParamKind::Keyword(Octaves::NAMES));
text_param!(Switch, ParamKind::Keyword(Switch::NAMES));
text_param!(Palette, ParamKind::Keyword(Palette::NAMES));
text_param!(Surface, ParamKind::Keyword(Surface::NAMES));

/// A group of parameters: the original's panel groups, then this re-make's own.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    Weather,
    Planet,
    Space,
    Advanced,
    /// This re-make's worlds beyond the paper's: which shells there are.
    Worlds,
    /// The rings and their texture.
    Rings,
    /// The sun's place and the night side's lights.
    Lights,
    /// A gas giant's bands and storms (`surface = gas`).
    Giant,
    /// This re-make's keys: the base sphere, the normals, time and seed.
    Mesh,
}

// Every group, in the panel's order, headed as the original's panel spelled it.
keyword_enum!(Group {
    Weather = "Weather",
    Planet = "Planet",
    Space = "Space!",
    Advanced = "Advanced",
    Worlds = "Worlds",
    Rings = "Rings",
    Lights = "Lights",
    Giant = "Giant",
    Mesh = "Mesh"
});

impl Group {
    /// Whether the original's panel had the group (the viewer opens those at start).
    pub fn is_original(self) -> bool {
        match self {
            Group::Weather | Group::Planet | Group::Space | Group::Advanced => true,
            Group::Worlds | Group::Rings | Group::Lights | Group::Giant | Group::Mesh => false,
        }
    }
}

/// How the viewer's panel shows a parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Panel {
    /// A control for its kind: a slider over its range, a number field, a colour
    /// button or a list of names.
    Edit,
    /// As `Edit`, but at most this much in the viewer (the command line allows more).
    EditUpTo(f64),
    /// Driven by the viewer's animation clock, not edited.
    Clock,
}

/// One parameter's row of the table: what `planet params`, README.md, the viewer's panel,
/// the validation and the viewer's rebuilds read.
#[derive(Clone, Debug)]
pub struct ParamSpec {
    pub key: &'static str,
    pub group: Group,
    pub kind: ParamKind,
    pub default: String,
    /// Inclusive range of a number.
    pub range: Option<(f64, f64)>,
    /// The meshes a change rebuilds (an export builds every mesh anyway).
    /// Colours, opacities, the cloud density and the ground's colour bands are shading
    /// inputs (uniforms), so changing them rebuilds nothing; the sea level moves the water
    /// and, through the uniforms, the ground's bands.
    pub rebuilds: ShellSet,
    /// Whether a change makes a new base sphere (its memory is checked).
    pub base_sphere: bool,
    pub panel: Panel,
    /// The one shell the parameter shapes or colours, where there is one: its row says so
    /// while that shell is off.
    pub shell: Option<Shell>,
    pub effect: &'static str,
}

impl ParamSpec {
    /// The shells a change rebuilds, as the Python module and JavaScript list them: its
    /// meshes, or every shell where it makes a new base sphere.
    pub fn rebuilt_shells(&self) -> ShellSet {
        if self.base_sphere {
            ShellSet::filter(|_| true)
        } else {
            self.rebuilds
        }
    }

    /// Whether `value` (as [`ParamValue::as_number`] gives it) lies in the range, bounds
    /// included. A bound is rounded to the parameter's own type first, as every value
    /// written for it is: `0.1` written as a value and `0.1` the bound are the same `f32`.
    pub fn admits(&self, value: f64) -> bool {
        let Some((lo, hi)) = self.range else {
            return true;
        };
        let (lo, hi) = match self.kind {
            ParamKind::Number => (lo as f32 as f64, hi as f32 as f64),
            _ => (lo, hi),
        };
        (lo..=hi).contains(&value)
    }

    /// What is allowed, in words, as error messages and `planet params` state it.
    pub fn range_text(&self) -> String {
        match (self.kind, self.range) {
            (_, Some((a, b))) => format!("{a} to {b}"),
            (ParamKind::Keyword(names), None) => format!("one of {}", names.join(", ")),
            (ParamKind::Color, None) => "a colour \"#rrggbb\"".into(),
            (ParamKind::Number, None) => "a finite number".into(),
            (ParamKind::Integer, None) => "a whole number".into(),
        }
    }
}

macro_rules! define_params {
    ($( $group:ident { $(
        $(#[doc = $doc:literal])+
        $field:ident : $ty:ty = $default:expr, range: $range:expr, rebuilds: [$($shell:ident),*]
            $(, base_sphere: $base:literal)? $(, panel: $panel:expr)? $(, of: $of:ident)?;
    )* } )*) => {
        /// Every parameter of the planet. `Default` is the paper's default planet.
        #[derive(Clone, Debug, PartialEq)]
        pub struct Params {
            $($( $(#[doc = $doc])+ pub $field: $ty, )*)*
        }

        impl Default for Params {
            fn default() -> Self {
                Params { $($( $field: $default, )*)* }
            }
        }

        /// Every parameter's row, in panel order.
        static SPECS: std::sync::LazyLock<Vec<ParamSpec>> = std::sync::LazyLock::new(|| {
            let d = Params::default();
            vec![$($( ParamSpec {
                key: stringify!($field),
                group: Group::$group,
                kind: <$ty as ParamValue>::KIND,
                default: d.$field.to_string(),
                range: $range,
                rebuilds: ShellSet::of(&[$(Shell::$shell),*]),
                base_sphere: false $(|| $base)?,
                panel: define_params!(@panel $($panel)?),
                shell: None $(.or(Some(Shell::$of)))?,
                effect: concat!($($doc),+).trim(),
            }, )*)*]
        });

        impl Params {
            /// Every parameter's key, group, kind, default, range, rebuilds and effect, in
            /// panel order.
            pub fn specs() -> &'static [ParamSpec] {
                &SPECS
            }

            /// Sets one parameter from its text form (`--set key=value`, a TOML value).
            /// Checks the type here; ranges are checked by [`Params::validate`].
            pub fn set(&mut self, key: &str, value: &str) -> Result<(), ParamError> {
                let invalid = |allowed: String| ParamError::invalid(key, value, allowed);
                match key {
                    $($( stringify!($field) => {
                        self.$field = <$ty as ParamValue>::parse_value(value).map_err(invalid)?;
                    } )*)*
                    _ => return Err(unknown_key(key)),
                }
                Ok(())
            }

            /// Each parameter's value as a number (`None` for colours and keywords), in
            /// panel order.
            fn numbers(&self) -> [Option<f64>; define_params!(@count $($($field)*)*)] {
                [$($( ParamValue::as_number(&self.$field), )*)*]
            }

            /// Parameter `key`'s value as text (`--set` and `planet params` spell it so);
            /// empty for an unknown key.
            pub fn value_text(&self, key: &str) -> String {
                match key {
                    $($( stringify!($field) => self.$field.to_string(), )*)*
                    _ => String::new(),
                }
            }

            /// Every parameter as a TOML table, in panel order (`planet.toml`).
            pub fn to_toml_table(&self) -> toml::Table {
                let mut t = toml::Table::new();
                $($( t.insert(stringify!($field).into(), ParamValue::to_toml(&self.$field)); )*)*
                t
            }
        }
    };
    (@panel) => { Panel::Edit };
    (@panel $p:expr) => { $p };
    (@count) => { 0 };
    (@count $head:ident $($tail:ident)*) => { 1 + define_params!(@count $($tail)*) };
}

fn unknown_key(key: &str) -> ParamError {
    ParamError::UnknownKey {
        key: crate::error::one_line(key.into()),
        known: Params::specs()
            .iter()
            .map(|s| s.key)
            .collect::<Vec<_>>()
            .join(", "),
    }
}

/// The weather the paper's planet has: at this temperature and humidity the sea level and
/// cloud density are the parameters' own (the defaults of `temperature` and `humidity`).
pub const REFERENCE_TEMPERATURE: f32 = 18.0;
pub const REFERENCE_HUMIDITY: f32 = 80.0;

define_params! {
    Weather {
        /// Average temperature in degrees C. Raising it raises the sea level by the same
        /// amount (sea level used = sea_level + temperature - 18).
        temperature: f32 = REFERENCE_TEMPERATURE, range: Some((-100.0, 100.0)), rebuilds: [Water];
        /// Humidity in percent. Raising it raises the cloud density by the same amount / 100,
        /// clamped to 0..1 (density used = cloud_density + (humidity - 80) / 100).
        humidity: f32 = REFERENCE_HUMIDITY, range: Some((0.0, 100.0)), rebuilds: [], of: Clouds;
    }
    Planet {
        /// Mountain altitude A: the elevation is A times the nine-octave noise sum.
        altitude: f32 = 40.0, range: Some((0.0, 1000.0)), rebuilds: [Ground];
        /// Pole size P: how far the polar snow caps reach towards the equator (0 = none).
        pole_size: f32 = 0.0, range: Some((0.0, 0.5)), rebuilds: [];
        /// Sea level O: offsets the water shell and shifts the ground colour bands.
        sea_level: f32 = 0.0, range: Some((-50.0, 1000.0)), rebuilds: [Water];
        /// Octave loop of the ground: figures (octave k at frequency s/k: broad, smooth
        /// continents, as the paper's figures show; the original's shader when they were
        /// made) or listing (s k: rugged, as the paper's Kod 1 and the final shader).
        octaves: Octaves = Octaves::Figures, range: None, rebuilds: [Ground];
    }
    Space {
        /// Atmosphere colour: its ambient and specular colour.
        atmosphere_color: Color = Color([0xdd, 0xdd, 0x00]), range: None, rebuilds: [], of: Atmosphere;
        /// Atmosphere altitude above the radius-300 ground sphere (default radius 400).
        atmosphere_altitude: f32 = 100.0, range: Some((0.0, 500.0)), rebuilds: [Atmosphere], of: Atmosphere;
    }
    Advanced {
        /// Atmosphere opacity (alpha of the atmosphere shell).
        atmosphere_opacity: f32 = 0.2, range: Some((0.0, 1.0)), rebuilds: [], of: Atmosphere;
        /// Cloud animation ca: how fast the clouds change with time.
        cloud_animation: f32 = 0.5, range: Some((0.0, 50.0)), rebuilds: [Clouds], of: Clouds;
        /// Cloud colour (diffuse and ambient colour of the clouds).
        cloud_color: Color = Color([0xff, 0xff, 0xff]), range: None, rebuilds: [], of: Clouds;
        /// Cloud density: the clouds' opacity.
        cloud_density: f32 = 0.8, range: Some((0.0, 1.0)), rebuilds: [], of: Clouds;
        /// Cloud height ch: how far the cloud noise pushes the cloud shell in and out.
        cloud_height: f32 = 16.0, range: Some((0.0, 1000.0)), rebuilds: [Clouds], of: Clouds;
        /// Cloud limit: a cloud is wherever the cloud noise f >= this limit (higher = fewer).
        cloud_limit: f32 = 0.25, range: Some((-1.0, 1.0)), rebuilds: [Clouds], of: Clouds;
        /// Cloud variation cv: spatial frequency of the cloud noise (higher = smaller clouds).
        cloud_variation: f32 = 0.007, range: Some((0.0, 0.02)), rebuilds: [Clouds], of: Clouds;
        /// Ocean roughness rho: height of the waves on the water shell.
        ocean_roughness: f32 = 1.5, range: Some((0.0, 5.0)), rebuilds: [Water], of: Water;
        /// Ocean intensity k: spatial and temporal frequency of the waves.
        ocean_intensity: f32 = 0.15, range: Some((0.0, 1.0)), rebuilds: [Water], of: Water;
        /// Surface intensity s: spatial frequency of the ground noise (lower = broader
        /// continents and mountains).
        surface_intensity: f32 = 0.01, range: Some((0.0, 0.1)), rebuilds: [Ground];
        /// Surface noise offset o: added to every ground noise coordinate; moves the
        /// continents.
        noise_offset: f32 = 0.0, range: Some((0.0, 10000.0)), rebuilds: [Ground];
    }
    Worlds {
        /// The water shell: on (the paper's) or off (a dry world: no sea, though the
        /// ground's colour bands still follow the sea level).
        water: Switch = Switch::On, range: None, rebuilds: [Water], of: Water;
        /// The clouds: on (the paper's) or off.
        clouds: Switch = Switch::On, range: None, rebuilds: [Clouds], of: Clouds;
        /// The atmosphere shell: on (the paper's) or off (an airless world).
        atmosphere: Switch = Switch::On, range: None, rebuilds: [Atmosphere], of: Atmosphere;
        /// The surface: rock (the paper's) or gas (a giant: no relief and no sea, its colour
        /// in latitude bands and storms that drift with time; the group Giant).
        surface: Surface = Surface::Rock, range: None, rebuilds: [Ground, Water];
        /// The ground's colours: earth (the paper's bands) or grey (a moon's).
        palette: Palette = Palette::Earth, range: None, rebuilds: [Ground];
        /// Craters on the ground (0 = none, the paper's), with the shape of Lague's
        /// Solar-System; centres and sizes drawn from the seed (MODEL.md, "Craters").
        craters: u32 = 0, range: Some((0.0, 10000.0)), rebuilds: [Ground];
        /// The smallest crater radius, in planet radii.
        crater_radius_min: f32 = 0.01, range: Some((0.001, 0.5)), rebuilds: [Ground];
        /// The largest crater radius, in planet radii.
        crater_radius_max: f32 = 0.1, range: Some((0.001, 0.5)), rebuilds: [Ground];
        /// How far the sizes lean to small craters (0: uniform between the radii).
        crater_size_bias: f32 = 0.6, range: Some((0.0, 0.95)), rebuilds: [Ground];
        /// Crater depth: the shape's factor (1: a crater as deep as Lague's on a planet of
        /// this radius).
        crater_depth: f32 = 1.0, range: Some((0.0, 10.0)), rebuilds: [Ground];
        /// How steeply a crater's rim rises.
        crater_rim_steepness: f32 = 0.13, range: Some((0.0, 2.0)), rebuilds: [Ground];
        /// How far a crater's rim reaches beyond its radius, in radii.
        crater_rim_width: f32 = 1.6, range: Some((0.0, 5.0)), rebuilds: [Ground];
        /// Axial tilt in degrees: the planet and its rings lean their north pole this far
        /// from +Y towards +Z, the original camera (0 = upright, the paper's).
        axial_tilt: f32 = 0.0, range: Some((-90.0, 90.0)),
            rebuilds: [Ground, Water, Clouds, Atmosphere, Rings];
    }
    Rings {
        /// The rings: off (the paper's) or on, an annulus in the equatorial plane.
        rings: Switch = Switch::Off, range: None, rebuilds: [Rings], of: Rings;
        /// The rings' inner radius, in planet radii (less than ring_outer).
        ring_inner: f32 = 1.4, range: Some((1.1, 5.0)), rebuilds: [Rings], of: Rings;
        /// The rings' outer radius, in planet radii.
        ring_outer: f32 = 2.3, range: Some((1.1, 5.0)), rebuilds: [Rings], of: Rings;
        /// The rings' base colour, which the ringlets lighten and darken.
        ring_color: Color = Color([0xd8, 0xc6, 0xa0]), range: None, rebuilds: [], of: Rings;
        /// The rings' opacity where they are densest.
        ring_opacity: f32 = 0.8, range: Some((0.0, 1.0)), rebuilds: [], of: Rings;
        /// How much the seeded ringlets vary the rings' opacity and colour (0: even).
        ring_ringlets: f32 = 0.6, range: Some((0.0, 1.0)), rebuilds: [], of: Rings;
        /// Gaps in the rings (as Saturn's Cassini division), placed by the seed.
        ring_gaps: u32 = 2, range: Some((0.0, 8.0)), rebuilds: [], of: Rings;
    }
    Lights {
        /// The sun's azimuth in degrees: the light turns this far about the planet's axis
        /// (+Y) from the original's place (0); 180 puts it behind the planet.
        sun_azimuth: f32 = 0.0, range: Some((-180.0, 180.0)), rebuilds: [];
        /// Night lights: how bright the warm points of light on the night side of the land
        /// are, where people would live (0 = none, the paper's; MODEL.md, "Night lights").
        night_lights: f32 = 0.0, range: Some((0.0, 10.0)), rebuilds: [];
        /// The night lights' colour.
        night_light_color: Color = Color([0xff, 0xc8, 0x6e]), range: None, rebuilds: [];
        /// How many places are lit, of those people would live in (0: none, 1: most).
        night_light_density: f32 = 0.5, range: Some((0.0, 1.0)), rebuilds: [];
    }
    Giant {
        /// A gas giant's light bands (zones) from pole to pole (MODEL.md, "Gas giants").
        gas_bands: u32 = 7, range: Some((1.0, 40.0)), rebuilds: [Ground];
        /// The zones' colour.
        gas_zone_color: Color = Color([0xe8, 0xd5, 0xb0]), range: None, rebuilds: [Ground];
        /// The belts' colour, between the zones.
        gas_belt_color: Color = Color([0xa8, 0x6e, 0x48]), range: None, rebuilds: [Ground];
        /// The storms' colour.
        gas_storm_color: Color = Color([0xc4, 0x5a, 0x3c]), range: None, rebuilds: [Ground];
        /// How far the bands' edges wave (0: straight bands).
        gas_turbulence: f32 = 0.6, range: Some((0.0, 3.0)), rebuilds: [Ground];
        /// Storms: oval swirls of a few degrees, placed by the seed.
        gas_storms: u32 = 3, range: Some((0.0, 16.0)), rebuilds: [Ground];
        /// How fast the bands drift with time, each at its own speed and direction (0: still).
        gas_drift: f32 = 1.0, range: Some((0.0, 10.0)), rebuilds: [Ground];
    }
    Mesh {
        /// Segments of the base sphere: a UV sphere has segments x segments quads,
        /// (segments + 1)^2 vertices; an ico sphere about as many vertices.
        segments: u32 = 256, range: Some((3.0, 65000.0)),
            rebuilds: [Ground, Water, Clouds, Atmosphere], base_sphere: true,
            panel: Panel::EditUpTo(2048.0);
        /// Base sphere: uv (the original's, with poles and a seam) or ico (geodesic, none).
        sphere: SphereKind = SphereKind::Uv, range: None,
            rebuilds: [Ground, Water, Clouds, Atmosphere], base_sphere: true;
        /// Vertex normals: analytic (exact, from the noise gradient), average
        /// (angle-weighted face normals) or flat (one per triangle, the original's look).
        normals: NormalMethod = NormalMethod::Analytic, range: None,
            rebuilds: [Ground, Water, Clouds, Atmosphere];
        /// Time tau of the water and cloud noise (the original advanced it by 4 per second).
        time: f32 = 0.0, range: Some((-1.0e6, 1.0e6)), rebuilds: [Water, Clouds],
            panel: Panel::Clock;
        /// Loop period, in tau (4 per second; 0: no loop, the original's motion). Above 0
        /// the water and cloud noise repeat with this period: a cross-fade of two time
        /// windows one period apart (variance kept), so time + period looks as time.
        /// `planet export --animate S --loop` sets it to 4 S.
        loop_period: f32 = 0.0, range: Some((0.0, 1.0e6)), rebuilds: [Water, Clouds];
        /// Seed: 0 is the original planet; any other value shifts the noise offsets of the
        /// ground, water and clouds by amounts derived from it, giving another planet.
        seed: u32 = 0, range: Some((0.0, 4294967295.0)), rebuilds: [Ground, Water, Clouds];
    }
}

impl Params {
    /// The shells this planet has: the ground and the sun always, the water, clouds and
    /// atmosphere where their switch is on.
    pub fn shells(&self) -> ShellSet {
        ShellSet::filter(|s| match s {
            Shell::Ground | Shell::Sun => true,
            Shell::Water => self.water == Switch::On && self.surface == Surface::Rock,
            Shell::Clouds => self.clouds == Switch::On,
            Shell::Atmosphere => self.atmosphere == Switch::On,
            Shell::Rings => self.rings == Switch::On,
        })
    }

    /// The shells that move with time: the water and clouds ([`Shell::ANIMATED`]), and a gas
    /// giant's ground while its bands drift. The frames of `--animate`, the bindings'
    /// `frame` and the add-on's frame handler build these.
    pub fn moving_shells(&self) -> ShellSet {
        let drifting = self.surface == Surface::Gas && self.gas_drift > 0.0;
        ShellSet::filter(|s| s.is_animated() || (s == Shell::Ground && drifting))
    }

    /// Whether the planet has night lights: `night_lights` above 0 on a rocky planet (a gas
    /// giant has no land to live on).
    pub fn has_night_lights(&self) -> bool {
        self.night_lights > 0.0 && self.surface == Surface::Rock
    }

    /// The parameter that switches `shell` on and off, where one does.
    pub fn switch_of(shell: Shell) -> Option<&'static str> {
        match shell {
            Shell::Ground | Shell::Sun => None,
            Shell::Water => Some("water"),
            Shell::Clouds => Some("clouds"),
            Shell::Atmosphere => Some("atmosphere"),
            Shell::Rings => Some("rings"),
        }
    }

    /// The row of parameter `key`.
    pub fn spec(key: &str) -> Result<&'static ParamSpec, ParamError> {
        Self::specs()
            .iter()
            .find(|s| s.key == key)
            .ok_or_else(|| unknown_key(key))
    }

    /// Sets one parameter from `key=value`, as `--set` writes it (spaces around the key
    /// and the value are ignored). Checks the type; ranges are [`Params::validate`]'s.
    pub fn set_assignment(&mut self, assignment: &str) -> Result<(), ParamError> {
        let Some((key, value)) = assignment.split_once('=') else {
            return Err(ParamError::invalid(
                assignment,
                "",
                "KEY=VALUE, e.g. --set altitude=60",
            ));
        };
        self.set(key.trim(), value.trim())
    }

    /// Checks every value against its range, once, where parameters enter. A pure
    /// function of the values: whether the machine has the memory for the meshes is
    /// `memory::check`'s question, asked where a build is requested.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (spec, v) in Self::specs().iter().zip(self.numbers()) {
            if let Some(v) = v
                && !spec.admits(v)
            {
                return Err(ParamError::invalid(
                    spec.key,
                    self.value_text(spec.key),
                    spec.range_text(),
                ));
            }
        }
        if self.rings == Switch::On && self.ring_outer <= self.ring_inner {
            return Err(ParamError::invalid(
                "ring_outer",
                self.value_text("ring_outer"),
                format!("more than ring_inner ({})", self.value_text("ring_inner")),
            ));
        }
        Ok(())
    }

    /// The keys whose values differ between `self` and `other`.
    pub fn changed_keys(&self, other: &Params) -> Vec<&'static str> {
        let (a, b) = (self.to_toml_table(), other.to_toml_table());
        Self::specs()
            .iter()
            .map(|s| s.key)
            .filter(|k| a.get(*k) != b.get(*k))
            .collect()
    }

    /// The meshes a change from `self` to `other` rebuilds.
    pub fn rebuilds(&self, other: &Params) -> ShellSet {
        self.changed_keys(other)
            .into_iter()
            .filter_map(|k| Self::spec(k).ok())
            .fold(ShellSet::NONE, |s, spec| s.union(spec.rebuilds))
    }
}

/// The presets of `--preset`: the paper's figures. The paper does not state the figures'
/// slider values: `poles` and `highlands` are the best of a search over the two parameters
/// each caption names, with the camera, against Figures 2 and 3 (PERFORMANCE.md, "The
/// paper's figures").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Preset {
    /// The paper's default planet (Figure 4).
    #[default]
    Default,
    /// Larger poles and a lower sea (Figure 2).
    Poles,
    /// Less surface variation and higher mountains (Figure 3).
    Highlands,
    /// A moon: 400 craters, low hills, a grey ground and nothing but the ground.
    Moon,
    /// A gas giant with rings, tilted towards the camera.
    Ringed,
    /// The night side: the sun behind the planet, the night lights on.
    Night,
    /// Dusk on a ringed world: the terminator across its face, the lights coming on.
    Twilight,
}

keyword_enum!(Preset {
    Default = "default",
    Poles = "poles",
    Highlands = "highlands",
    Moon = "moon",
    Ringed = "ringed",
    Night = "night",
    Twilight = "twilight"
});

impl Preset {
    /// What the preset is, for `planet params` and `--help`.
    pub fn about(self) -> &'static str {
        match self {
            Preset::Default => "the paper's default planet (Figure 4)",
            Preset::Poles => "larger poles and a lower sea (Figure 2)",
            Preset::Highlands => "less surface variation and higher mountains (Figure 3)",
            Preset::Moon => "a moon: 400 craters, a grey ground, no water, clouds or air",
            Preset::Ringed => "a gas giant with rings and a 25-degree tilt",
            Preset::Night => "the night side: the sun behind the planet, its night lights on",
            Preset::Twilight => {
                "dusk on a tilted ringed world, the night lights along the terminator"
            }
        }
    }

    /// The preset's parameters.
    pub fn params(self) -> Params {
        let mut p = Params::default();
        match self {
            Preset::Default => {}
            Preset::Poles => {
                p.pole_size = 0.25;
                p.sea_level = -30.0;
            }
            Preset::Highlands => {
                p.surface_intensity = 0.007;
                p.altitude = 80.0;
            }
            Preset::Moon => {
                p.craters = 400;
                p.altitude = 6.0;
                p.palette = Palette::Grey;
                p.water = Switch::Off;
                p.clouds = Switch::Off;
                p.atmosphere = Switch::Off;
            }
            Preset::Ringed => {
                p.surface = Surface::Gas;
                p.clouds = Switch::Off;
                p.atmosphere_altitude = 12.0;
                p.atmosphere_color = Color([0xf0, 0xe0, 0xb8]);
                p.atmosphere_opacity = 0.15;
                p.rings = Switch::On;
                p.axial_tilt = 25.0;
                p.ring_inner = 1.35;
                p.ring_outer = 2.1;
            }
            Preset::Night => {
                p.sun_azimuth = 150.0;
                p.night_lights = 3.0;
                p.night_light_density = 0.8;
                p.cloud_density = 0.35;
            }
            Preset::Twilight => {
                p.sun_azimuth = 70.0;
                p.night_lights = 3.0;
                p.night_light_density = 0.7;
                p.rings = Switch::On;
                p.ring_inner = 1.35;
                p.ring_outer = 2.1;
                p.axial_tilt = 20.0;
                p.cloud_density = 0.4;
            }
        }
        p
    }
}

impl Params {
    /// The preset named `name` ([`Preset`]).
    pub fn preset(name: &str) -> Result<Params, ParamError> {
        name.parse::<Preset>()
            .map(Preset::params)
            .map_err(|_| ParamError::UnknownPreset {
                name: crate::error::one_line(name.into()),
                known: Preset::NAMES.join(", "),
            })
    }

    /// Applies the keys of the TOML file at `path` (`--config`, `planet.toml`,
    /// `Params.from_toml`). A file that cannot be read as one (a folder, a missing file,
    /// text that is not UTF-8) is the user's to correct: [`ParamError::ConfigFile`].
    pub fn apply_toml_file(&mut self, path: &std::path::Path) -> Result<(), ParamError> {
        let origin = crate::error::one_line(path.display().to_string());
        let refuse = |reason: String| ParamError::ConfigFile {
            path: origin.clone(),
            reason,
        };
        if path.is_dir() {
            return Err(refuse("is a folder".into()));
        }
        let bytes = std::fs::read(path).map_err(|e| {
            refuse(match e.kind() {
                std::io::ErrorKind::NotFound => "no such file".into(),
                _ => format!("cannot be read ({e})"),
            })
        })?;
        let text = String::from_utf8(bytes).map_err(|e| {
            let at = e.utf8_error().valid_up_to();
            refuse(format!("is not UTF-8 text (byte {at} is not)"))
        })?;
        self.apply_toml(&text, &origin)
    }

    /// Applies a TOML document's keys (a `--config` file or `planet.toml`).
    pub fn apply_toml(&mut self, text: &str, origin: &str) -> Result<(), ParamError> {
        let table: toml::Table = text.parse().map_err(|e: toml::de::Error| {
            let (line, col) = e.span().map(|s| line_col(text, s.start)).unwrap_or((1, 1));
            ParamError::Toml {
                file: origin.into(),
                line,
                col,
                message: e.message().to_string(),
            }
        })?;
        for (key, value) in &table {
            Self::spec(key)?;
            let text = match value {
                toml::Value::String(s) => s.clone(),
                toml::Value::Integer(i) => i.to_string(),
                toml::Value::Float(f) => f.to_string(),
                other => {
                    return Err(ParamError::invalid(
                        key.clone(),
                        other,
                        "a number, or a string for colours and keywords",
                    ));
                }
            };
            self.set(key, &text)?;
        }
        Ok(())
    }

    /// The parameters as the text of a `planet.toml` that regenerates them exactly.
    pub fn to_toml_string(&self) -> String {
        format!(
            "# little-planet parameters: `planet export --config planet.toml` makes this planet again.\n{}",
            toml::to_string(&self.to_toml_table()).expect("a flat table always serialises")
        )
    }

    /// The sea level the shells use: `sea_level + (temperature - 18)`.
    pub fn effective_sea_level(&self) -> f32 {
        self.sea_level + (self.temperature - REFERENCE_TEMPERATURE)
    }

    /// The cloud density the shells use: `clamp(cloud_density + (humidity - 80) / 100, 0, 1)`.
    pub fn effective_cloud_density(&self) -> f32 {
        (self.cloud_density + (self.humidity - REFERENCE_HUMIDITY) / 100.0).clamp(0.0, 1.0)
    }
}

fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
    (line, col)
}

/// A parameter's value as a binding receives it (Python's `float`, `int`, `str`, `bool`;
/// JavaScript's number, string, boolean): the bindings say only which it is, and
/// [`Params::with_values`] applies the table's rules to all of them alike.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Number(f64),
    Text(String),
    /// Anything else (a boolean, a list), as the binding shows it: always refused.
    Other(String),
}

/// A parameter's value as the bindings hand it out: Python's `float`, `int` or `str`,
/// JavaScript's number or string, serialised so (untagged) into `specs()`' defaults.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(untagged)]
pub enum Scalar {
    Number(f64),
    Integer(i64),
    Text(String),
}

/// One parameter's row as the bindings' `specs()` give it, the same shape in Python and
/// JavaScript: `min`, `max` and `names` are null where the kind has none.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SpecRow {
    pub key: &'static str,
    /// The panel heading.
    pub group: &'static str,
    /// `number`, `integer`, `color` or `keyword`.
    pub kind: &'static str,
    pub default: Scalar,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// A keyword's choices.
    pub names: Option<&'static [&'static str]>,
    /// The shells a change rebuilds.
    pub rebuilds: Vec<&'static str>,
    /// The one shell the parameter shapes or colours, where there is one.
    pub shell: Option<&'static str>,
    /// Whether the parameter is that shell's on/off switch.
    pub switch: bool,
    pub effect: &'static str,
}

impl ParamKind {
    /// The kind's name in the bindings' `specs()`.
    pub fn name(self) -> &'static str {
        match self {
            ParamKind::Number => "number",
            ParamKind::Integer => "integer",
            ParamKind::Color => "color",
            ParamKind::Keyword(_) => "keyword",
        }
    }
}

impl ParamSpec {
    /// This row as the bindings give it.
    pub fn row(&self) -> SpecRow {
        SpecRow {
            key: self.key,
            group: self.group.name(),
            kind: self.kind.name(),
            default: Params::default()
                .value(self.key)
                .expect("a key of the table"),
            min: self.range.map(|r| r.0),
            max: self.range.map(|r| r.1),
            names: match self.kind {
                ParamKind::Keyword(names) => Some(names),
                _ => None,
            },
            rebuilds: Shell::ALL
                .iter()
                .filter(|&&s| self.rebuilt_shells().has(s))
                .map(|s| s.name())
                .collect(),
            shell: self.shell.map(Shell::name),
            switch: self.shell.and_then(Params::switch_of) == Some(self.key),
            effect: self.effect,
        }
    }
}

impl Params {
    /// Every row of the table as the bindings' `specs()` give it, in panel order.
    pub fn spec_rows() -> Vec<SpecRow> {
        Params::specs().iter().map(ParamSpec::row).collect()
    }

    /// Parameter `key`'s value as the bindings hand it out (`Params.to_dict()`,
    /// `params()`): numbers as numbers, whole ones as integers, the rest as text.
    pub fn value(&self, key: &str) -> Result<Scalar, ParamError> {
        let spec = Params::spec(key)?;
        let text = self.value_text(key);
        Ok(match spec.kind {
            ParamKind::Number => Scalar::Number(text.parse().expect("a number")),
            ParamKind::Integer => Scalar::Integer(text.parse().expect("an integer")),
            ParamKind::Color | ParamKind::Keyword(_) => Scalar::Text(text),
        })
    }

    /// Every parameter with its value, in panel order.
    pub fn values(&self) -> Vec<(&'static str, Scalar)> {
        Params::specs()
            .iter()
            .map(|s| (s.key, self.value(s.key).expect("a key of the table")))
            .collect()
    }
}

/// A number as `--set` writes it: whole numbers as integers, others in the shortest form of
/// the `f32` the table keeps (an `f32` that went through an `f64` comes back as itself).
pub fn number_text(n: f64) -> String {
    if n.fract() == 0.0 && n.abs() < 1e15 {
        format!("{}", n as i64)
    } else {
        format!("{}", n as f32)
    }
}

impl Params {
    /// `values` set over these parameters in order, each as `--set` sets it, then
    /// validated: the bindings' `Params(**values)` and `params(values)`.
    pub fn with_values(
        mut self,
        values: impl IntoIterator<Item = (String, Value)>,
    ) -> Result<Params, ParamError> {
        for (key, value) in values {
            let spec = Params::spec(&key)?;
            let text = match value {
                Value::Number(n) => number_text(n),
                Value::Text(s) => s,
                Value::Other(shown) => {
                    return Err(ParamError::invalid(&key, shown, spec.range_text()));
                }
            };
            self.set(&key, &text)?;
        }
        self.validate()?;
        Ok(self)
    }
}

/// `planet params`: every key with its default, range and effect, grouped as the panel.
pub fn params_table() -> String {
    let mut out = String::new();
    let mut group = None;
    for s in Params::specs() {
        if group != Some(s.group) {
            group = Some(s.group);
            out.push_str(&format!("\n[{}]\n", s.group));
        }
        out.push_str(&format!(
            "  {:<20} default {:<10} range {}\n      {}\n",
            s.key,
            s.default,
            s.range_text(),
            s.effect
        ));
    }
    out
}

/// The same table in Markdown, for README.md.
pub fn params_markdown() -> String {
    let mut out = String::from(
        "| key | group | default | range | effect |\n| --- | --- | --- | --- | --- |\n",
    );
    for s in Params::specs() {
        out.push_str(&format!(
            "| `{}` | {} | `{}` | {} | {} |\n",
            s.key,
            s.group,
            s.default,
            s.range_text(),
            s.effect
        ));
    }
    out
}
