//! The five shells of the original, as a type: every list of shells, every per-shell
//! table and every per-shell rule is indexed by [`Shell`] and matched exhaustively, so a
//! shell cannot be misspelt or forgotten.

use std::fmt;
use std::ops::{Index, IndexMut};

/// The one list of shells: the enum, [`Shell::ALL`], [`Shell::COUNT`] and [`Shell::name`]
/// come from it, and every per-shell table ([`PerShell`], [`ShellSet`]) is sized by it. A
/// new shell is one line here and an arm in each fact below, which the compiler asks for.
macro_rules! shells {
    ($($(#[$doc:meta])* $variant:ident = $name:literal,)*) => {
        /// One shell of the planet, in the original's order (ground, water, clouds,
        /// atmosphere), then the sun.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum Shell {
            $($(#[$doc])* $variant,)*
        }

        impl Shell {
            /// How many shells there are: the length of every per-shell table.
            pub const COUNT: usize = <[&str]>::len(&[$($name),*]);
            /// Every shell, in export order.
            pub const ALL: [Shell; Shell::COUNT] = [$(Shell::$variant),*];

            /// The shell's name: the glTF node and mesh name, the OBJ file's stem, the
            /// shader's `fs_` suffix, the bindings' key.
            pub const fn name(self) -> &'static str {
                match self {
                    $(Shell::$variant => $name,)*
                }
            }
        }
    };
}

shells! {
    /// The displaced ground ("surface"), with the biome colours.
    Ground = "ground",
    /// The animated water ("ocean").
    Water = "water",
    /// The animated clouds, cut along the cloud limit.
    Clouds = "clouds",
    /// The transparent atmosphere sphere.
    Atmosphere = "atmosphere",
    /// The rings: an annulus in the equatorial plane, coloured and made transparent by a
    /// 1D texture (off by default).
    Rings = "rings",
    /// The small unlit sphere at the light.
    Sun = "sun",
}

impl Shell {
    /// The animated shells ([`Shell::is_animated`]), in [`Shell::ALL`] order: the shells of
    /// every frame, of the per-frame update, of the bindings' `frame` and of the add-on's
    /// keyframes.
    pub const ANIMATED: [Shell; Shell::ANIMATED_COUNT] = {
        let mut out = [Shell::Ground; Shell::ANIMATED_COUNT];
        let (mut i, mut n) = (0, 0);
        while i < Shell::COUNT {
            if Shell::ALL[i].is_animated() {
                out[n] = Shell::ALL[i];
                n += 1;
            }
            i += 1;
        }
        out
    };
    /// How many shells are animated.
    pub const ANIMATED_COUNT: usize = {
        let (mut i, mut n) = (0, 0);
        while i < Shell::COUNT {
            if Shell::ALL[i].is_animated() {
                n += 1;
            }
            i += 1;
        }
        n
    };
    /// The order the renderer draws the shells in ([`Shell::draw_rank`]): the opaque ones
    /// first, then the transparent ones from the inside out.
    pub const DRAW_ORDER: [Shell; Shell::COUNT] = {
        let mut out = Shell::ALL;
        // An insertion sort: `sort_by_key` is not const.
        let mut i = 1;
        while i < Shell::COUNT {
            let mut j = i;
            while j > 0 && out[j - 1].draw_rank() > out[j].draw_rank() {
                let t = out[j];
                out[j] = out[j - 1];
                out[j - 1] = t;
                j -= 1;
            }
            i += 1;
        }
        out
    };

    /// The shell's position in [`Shell::ALL`] (and in every per-shell array).
    pub const fn index(self) -> usize {
        self as usize
    }

    /// Whether the shell casts shadows: only the ground did in the original (the Blender
    /// scene turns the others' shadows off).
    pub const fn casts_shadow(self) -> bool {
        match self {
            Shell::Ground | Shell::Rings => true,
            Shell::Water | Shell::Clouds | Shell::Atmosphere | Shell::Sun => false,
        }
    }

    /// Whether both faces of the shell are drawn (the rings, seen from above and below).
    pub const fn double_sided(self) -> bool {
        match self {
            Shell::Rings => true,
            Shell::Ground | Shell::Water | Shell::Clouds | Shell::Atmosphere | Shell::Sun => false,
        }
    }

    /// Whether the shell moves with time (the original's tau): water and clouds.
    pub const fn is_animated(self) -> bool {
        match self {
            Shell::Water | Shell::Clouds => true,
            Shell::Ground | Shell::Atmosphere | Shell::Rings | Shell::Sun => false,
        }
    }

    /// Whether the shell's triangles change with time: the clouds, cut along the cloud
    /// limit (Blender can motion-blur only a mesh whose topology stays).
    pub const fn changes_topology(self) -> bool {
        match self {
            Shell::Clouds => true,
            Shell::Ground | Shell::Water | Shell::Atmosphere | Shell::Rings | Shell::Sun => false,
        }
    }

    /// Whether an OBJ export holds the shell: the sun is only in glTF, beside its light.
    pub const fn in_obj(self) -> bool {
        match self {
            Shell::Ground | Shell::Water | Shell::Clouds | Shell::Atmosphere | Shell::Rings => true,
            Shell::Sun => false,
        }
    }

    /// Whether the shell is the same mesh for every parameter set: the sun, a fixed sphere.
    pub const fn is_fixed(self) -> bool {
        match self {
            Shell::Sun => true,
            Shell::Ground | Shell::Water | Shell::Clouds | Shell::Atmosphere | Shell::Rings => {
                false
            }
        }
    }

    /// Whether the shell's node sits at the light (the sun); every other shell is centred
    /// on the origin.
    pub const fn at_light(self) -> bool {
        match self {
            Shell::Sun => true,
            Shell::Ground | Shell::Water | Shell::Clouds | Shell::Atmosphere | Shell::Rings => {
                false
            }
        }
    }

    /// Where the renderer draws the shell in [`Shell::DRAW_ORDER`], lowest first: the
    /// opaque ground and sun, then the transparent shells from the inside out, each
    /// blending over what lies below it (the rings before the atmosphere, which covers
    /// their far side behind the planet's limb).
    pub const fn draw_rank(self) -> u8 {
        match self {
            Shell::Ground => 0,
            Shell::Sun => 1,
            Shell::Water => 2,
            Shell::Clouds => 3,
            Shell::Rings => 4,
            Shell::Atmosphere => 5,
        }
    }
}

impl fmt::Display for Shell {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// One value per shell, indexed by [`Shell`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PerShell<T>(pub [T; Shell::COUNT]);

impl<T> PerShell<T> {
    /// The value of each shell from `f`.
    pub fn from_fn(mut f: impl FnMut(Shell) -> T) -> PerShell<T> {
        PerShell(Shell::ALL.map(&mut f))
    }

    /// `(shell, value)` in [`Shell::ALL`] order.
    pub fn iter(&self) -> impl Iterator<Item = (Shell, &T)> {
        Shell::ALL.into_iter().zip(self.0.iter())
    }
}

impl<T> Index<Shell> for PerShell<T> {
    type Output = T;
    fn index(&self, s: Shell) -> &T {
        &self.0[s.index()]
    }
}

impl<T> IndexMut<Shell> for PerShell<T> {
    fn index_mut(&mut self, s: Shell) -> &mut T {
        &mut self.0[s.index()]
    }
}

/// A set of shells (which to draw, which to rebuild).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ShellSet(PerShell<bool>);

impl ShellSet {
    pub const NONE: ShellSet = ShellSet(PerShell([false; Shell::COUNT]));
    pub const ALL: ShellSet = ShellSet(PerShell([true; Shell::COUNT]));

    /// The set holding exactly `shells`.
    pub const fn of(shells: &[Shell]) -> ShellSet {
        let mut s = [false; Shell::COUNT];
        let mut i = 0;
        while i < shells.len() {
            s[shells[i].index()] = true;
            i += 1;
        }
        ShellSet(PerShell(s))
    }

    /// The shells for which `f` holds.
    pub fn filter(f: impl Fn(Shell) -> bool) -> ShellSet {
        ShellSet(PerShell::from_fn(f))
    }

    pub fn has(self, s: Shell) -> bool {
        self.0[s]
    }

    /// A mutable flag per shell (for a checkbox).
    pub fn flag_mut(&mut self, s: Shell) -> &mut bool {
        &mut self.0[s]
    }

    pub fn union(self, o: ShellSet) -> ShellSet {
        ShellSet::filter(|s| self.has(s) || o.has(s))
    }

    pub fn intersection(self, o: ShellSet) -> ShellSet {
        ShellSet::filter(|s| self.has(s) && o.has(s))
    }

    pub fn is_empty(self) -> bool {
        Shell::ALL.iter().all(|&s| !self.has(s))
    }

    /// The shells in the set, in [`Shell::ALL`] order.
    pub fn iter(self) -> impl Iterator<Item = Shell> {
        Shell::ALL.into_iter().filter(move |&s| self.has(s))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indices_follow_all() {
        for (i, s) in Shell::ALL.into_iter().enumerate() {
            assert_eq!(s.index(), i);
        }
    }

    #[test]
    fn derived_lists_follow_the_facts() {
        assert_eq!(Shell::ANIMATED, [Shell::Water, Shell::Clouds]);
        let mut order = Shell::ALL;
        order.sort_by_key(|s| s.draw_rank());
        assert_eq!(Shell::DRAW_ORDER, order);
        assert_eq!(
            Shell::DRAW_ORDER,
            [
                Shell::Ground,
                Shell::Sun,
                Shell::Water,
                Shell::Clouds,
                Shell::Rings,
                Shell::Atmosphere
            ]
        );
    }

    #[test]
    fn sets() {
        let a = ShellSet::of(&[Shell::Water, Shell::Clouds]);
        assert_eq!(a, ShellSet::filter(Shell::is_animated));
        assert_eq!(a.iter().collect::<Vec<_>>(), [Shell::Water, Shell::Clouds]);
        assert!(a.intersection(ShellSet::of(&[Shell::Ground])).is_empty());
        assert_eq!(a.union(ShellSet::NONE), a);
        assert!(ShellSet::NONE.is_empty());
    }
}
