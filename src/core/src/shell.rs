//! The five shells of the original, as a type: every list of shells, every per-shell
//! table and every per-shell rule is indexed by [`Shell`] and matched exhaustively, so a
//! shell cannot be misspelt or forgotten.

use std::fmt;
use std::ops::{Index, IndexMut};

/// One shell of the planet, in the original's order (ground, water, clouds, atmosphere),
/// then the sun.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Shell {
    /// The displaced ground ("surface"), with the biome colours.
    Ground = 0,
    /// The animated water ("ocean").
    Water = 1,
    /// The animated clouds, cut along the cloud limit.
    Clouds = 2,
    /// The transparent atmosphere sphere.
    Atmosphere = 3,
    /// The small unlit sphere at the light.
    Sun = 4,
}

impl Shell {
    /// Every shell, in export order.
    pub const ALL: [Shell; 5] = [
        Shell::Ground,
        Shell::Water,
        Shell::Clouds,
        Shell::Atmosphere,
        Shell::Sun,
    ];

    /// The shell's name: the glTF node and mesh name, the OBJ file's stem, the shader's
    /// `fs_` suffix.
    pub const fn name(self) -> &'static str {
        match self {
            Shell::Ground => "ground",
            Shell::Water => "water",
            Shell::Clouds => "clouds",
            Shell::Atmosphere => "atmosphere",
            Shell::Sun => "sun",
        }
    }

    /// The shell's position in [`Shell::ALL`] (and in every per-shell array).
    pub const fn index(self) -> usize {
        self as usize
    }

    /// Whether the shell casts shadows: only the ground did in the original (the Blender
    /// scene turns the others' shadows off).
    pub const fn casts_shadow(self) -> bool {
        matches!(self, Shell::Ground)
    }

    /// Whether the shell moves with time (the original's tau): water and clouds.
    pub const fn is_animated(self) -> bool {
        match self {
            Shell::Water | Shell::Clouds => true,
            Shell::Ground | Shell::Atmosphere | Shell::Sun => false,
        }
    }

    /// Whether the shell's triangles change with time: the clouds, cut along the cloud
    /// limit (Blender can motion-blur only a mesh whose topology stays).
    pub const fn changes_topology(self) -> bool {
        matches!(self, Shell::Clouds)
    }

    /// Whether an OBJ export holds the shell: the sun is only in glTF, beside its light.
    pub const fn in_obj(self) -> bool {
        match self {
            Shell::Ground | Shell::Water | Shell::Clouds | Shell::Atmosphere => true,
            Shell::Sun => false,
        }
    }

    /// Whether the shell is the same mesh for every parameter set: the sun, a fixed sphere.
    pub const fn is_fixed(self) -> bool {
        matches!(self, Shell::Sun)
    }

    /// Whether the shell's node sits at the light (the sun); every other shell is centred
    /// on the origin.
    pub const fn at_light(self) -> bool {
        matches!(self, Shell::Sun)
    }
}

impl fmt::Display for Shell {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// One value per shell, indexed by [`Shell`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PerShell<T>(pub [T; 5]);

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
    pub const NONE: ShellSet = ShellSet(PerShell([false; 5]));
    pub const ALL: ShellSet = ShellSet(PerShell([true; 5]));

    /// The set holding exactly `shells`.
    pub const fn of(shells: &[Shell]) -> ShellSet {
        let mut s = [false; 5];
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
    fn sets() {
        let a = ShellSet::of(&[Shell::Water, Shell::Clouds]);
        assert_eq!(a, ShellSet::filter(Shell::is_animated));
        assert_eq!(a.iter().collect::<Vec<_>>(), [Shell::Water, Shell::Clouds]);
        assert!(a.intersection(ShellSet::of(&[Shell::Ground])).is_empty());
        assert_eq!(a.union(ShellSet::NONE), a);
        assert!(ShellSet::NONE.is_empty());
    }
}
