//! The colours a picture is drawn in around the scene's own: the dark slate theme
//! made for a projector, and a light one for a slide, a handout or a page with a
//! white background.
//!
//! A scene's colours are chosen for the dark background. The light theme keeps
//! every hue and turns greys round (the white aircraft, the S² wireframe and the
//! grey ghosts become charcoal and mid grey), darkens the bright hues a little so
//! that yellow still reads on near-white, and draws text dark on a light halo.

use crate::scene::Color;

/// What the picture is drawn on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Theme {
    /// A dark slate gradient, light text: made for a projector (the default).
    #[default]
    Dark,
    /// A pale grey gradient, dark text: for a slide or a page that is white.
    Light,
}

/// A colour whose saturation (HSV: (max − min) / max of its channels) is under this
/// counts as a grey, and is turned round in the light theme.
const GREY_SATURATION: f32 = 0.2;

impl Theme {
    /// Every theme, in the order `--theme` lists them.
    pub const ALL: [Theme; 2] = [Theme::Dark, Theme::Light];

    /// Its name on the command line.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Theme::Dark => "dark",
            Theme::Light => "light",
        }
    }

    /// The theme called `name` (`"dark"` or `"light"`), if there is one.
    ///
    /// ```
    /// # use versor::render::Theme;
    /// assert_eq!(Theme::from_name("light"), Some(Theme::Light));
    /// assert_eq!(Theme::from_name("sepia"), None);
    /// ```
    #[must_use]
    pub fn from_name(name: &str) -> Option<Theme> {
        Theme::ALL.into_iter().find(|t| t.name() == name)
    }

    /// The background gradient of a view, (top, bottom) in linear RGB: the main
    /// view's, or a little darker (dark theme: lighter) for an inset, so that the
    /// insets read as panels.
    #[must_use]
    pub fn background(self, main: bool) -> ([f32; 4], [f32; 4]) {
        match (self, main) {
            (Theme::Dark, true) => ([0.055, 0.062, 0.082, 1.0], [0.012, 0.013, 0.018, 1.0]),
            (Theme::Dark, false) => ([0.085, 0.092, 0.115, 1.0], [0.035, 0.038, 0.048, 1.0]),
            (Theme::Light, true) => ([0.86, 0.87, 0.89, 1.0], [0.66, 0.67, 0.70, 1.0]),
            (Theme::Light, false) => ([0.70, 0.71, 0.74, 1.0], [0.56, 0.57, 0.60, 1.0]),
        }
    }

    /// A scene colour as this theme draws it (sRGB, alpha kept). Dark: unchanged.
    /// Light: a grey (saturation under 0.2) of value v becomes one of value
    /// 0.24 + 0.45 (1 − v), so white is charcoal and black mid grey; any other colour
    /// keeps its hue and saturation at 0.8 of its value.
    ///
    /// ```
    /// # use versor::render::Theme;
    /// # use versor::scene::Color;
    /// assert_eq!(Theme::Dark.color(Color::rgb(250, 200, 40)), Color::rgb(250, 200, 40));
    /// assert_eq!(Theme::Light.color(Color::rgb(255, 255, 255)), Color::rgb(61, 61, 61));
    /// assert_eq!(Theme::Light.color(Color::rgb(250, 200, 40)), Color::rgb(200, 160, 32));
    /// ```
    #[must_use]
    pub fn color(self, c: Color) -> Color {
        let [r, g, b, a] = c.0;
        match self {
            Theme::Dark => c,
            Theme::Light => {
                let max = f32::from(r.max(g).max(b));
                let min = f32::from(r.min(g).min(b));
                let turned = |v: f32| 0.24 + 0.45 * (1.0 - v);
                if max == 0.0 {
                    let v = (turned(0.0) * 255.0).round() as u8;
                    return Color([v, v, v, a]);
                }
                // a grey keeps its slight tint, its value turned round
                let scale = if (max - min) / max < GREY_SATURATION { turned(max / 255.0) * 255.0 / max } else { 0.8 };
                let s = |v: u8| (f32::from(v) * scale).round().clamp(0.0, 255.0) as u8;
                Color([s(r), s(g), s(b), a])
            }
        }
    }

    /// The colour a label's text is drawn in (sRGB), from its scene colour. Dark:
    /// a third of the way to white, so that a dark hue (the yaw ring's blue) still
    /// reads on the dark background while keeping its hue. Light: the theme's
    /// colour at 0.75 of its value, so that it reads on the pale one. Either way, a
    /// colour that would stand less than [`TEXT_CONTRAST`] : 1 from its halo (WCAG's
    /// contrast of relative luminances, (L₁ + 0.05) / (L₂ + 0.05)) is taken, in
    /// linear light and keeping its hue, to the luminance that gives it: a pale yellow
    /// darkened on the light theme, a deep blue lightened on the dark one.
    ///
    /// ```
    /// # use versor::render::Theme;
    /// # use versor::scene::Color;
    /// assert_eq!(Theme::Dark.text_rgb(Color::rgb(255, 255, 255)), [255, 255, 255]);
    /// assert_eq!(Theme::Dark.text_rgb(Color::rgb(60, 100, 220)), [125, 152, 232]);
    /// assert_eq!(Theme::Light.text_rgb(Color::rgb(60, 100, 220)), [36, 60, 132]);
    /// // black lightened to a grey that reads on the dark halo, yellow darkened to an
    /// // ochre that reads on the pale one
    /// assert_eq!(Theme::Dark.text_rgb(Color::rgb(0, 0, 0)), [121, 121, 121]);
    /// assert_eq!(Theme::Light.text_rgb(Color::rgb(245, 215, 80)), [123, 108, 39]);
    /// ```
    #[must_use]
    pub fn text_rgb(self, c: Color) -> [u8; 3] {
        let rgb = match self {
            Theme::Dark => {
                let [r, g, b, _] = c.0;
                [r, g, b].map(|v| (f32::from(v) + (255.0 - f32::from(v)) / 3.0).round() as u8)
            }
            Theme::Light => {
                let [r, g, b, _] = self.color(c).0;
                [r, g, b].map(|v| (f32::from(v) * 0.75).round() as u8)
            }
        };
        // (a little past the contrast asked, so that rounding to 8 bits keeps it)
        let halo = luminance(self.halo_rgb().map(srgb_to_linear));
        let linear = rgb.map(srgb_to_linear);
        let l = luminance(linear);
        match self {
            Theme::Dark => {
                let least = (TEXT_CONTRAST + 0.05) * (halo + 0.05) - 0.05;
                if l >= least {
                    return rgb;
                }
                // towards white: L + t (1 − L) = least
                let t = (least - l) / (1.0 - l);
                linear.map(|v| linear_to_srgb(v + t * (1.0 - v)))
            }
            Theme::Light => {
                let most = (halo + 0.05) / (TEXT_CONTRAST + 0.05) - 0.05;
                if l <= most {
                    return rgb;
                }
                linear.map(|v| linear_to_srgb(v * most / l))
            }
        }
    }

    /// The colour of plain text: inset titles and the scene's notes (sRGB).
    #[must_use]
    pub fn plain_text_rgb(self) -> [u8; 3] {
        match self {
            Theme::Dark => [225, 225, 230],
            Theme::Light => [30, 31, 36],
        }
    }

    /// The halo drawn round every piece of text, so that it reads over a tube of its
    /// own colour (sRGB).
    #[must_use]
    pub fn halo_rgb(self) -> [u8; 3] {
        match self {
            Theme::Dark => [10, 10, 14],
            Theme::Light => [238, 239, 242],
        }
    }

    /// The card behind the legend (sRGB), so that circles running through the
    /// corner do not cross the key.
    #[must_use]
    pub fn card_rgb(self) -> [u8; 3] {
        match self {
            Theme::Dark => [14, 15, 20],
            Theme::Light => [236, 237, 240],
        }
    }
}

/// The least contrast a label's text stands from its halo, WCAG's for body text.
pub const TEXT_CONTRAST: f32 = 4.5;

/// WCAG's relative luminance of a colour's linear channels: 0.2126 R + 0.7152 G +
/// 0.0722 B.
fn luminance([r, g, b]: [f32; 3]) -> f32 {
    0.2126 * r + 0.7152 * g + 0.0722 * b
}

/// An 8-bit sRGB value to linear light, [0, 1] (IEC 61966-2-1).
pub(crate) fn srgb_to_linear(v: u8) -> f32 {
    let c = f32::from(v) / 255.0;
    if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
}

/// Linear light in [0, 1] to the nearest 8-bit sRGB value.
pub(crate) fn linear_to_srgb(l: f32) -> u8 {
    let l = l.clamp(0.0, 1.0);
    let c = if l <= 0.003_130_8 { l * 12.92 } else { 1.055 * l.powf(1.0 / 2.4) - 0.055 };
    (c * 255.0).round() as u8
}

impl std::fmt::Display for Theme {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
