//! Rendering a figure to SVG text or PNG bytes with one drawing routine for both.
//!
//! Text uses DejaVu Sans, embedded in the binary and registered with plotters' `ab_glyph`
//! renderer, so PNGs render the same on a machine with no fontconfig or system fonts; the SVG
//! names the family `sans-serif` so viewers use an equivalent font.
//!
//! Raster layers (the top view's colour-mapped hillshade) are blitted into the PNG; in the SVG
//! they become one embedded `<image>` (a PNG data URI) instead of thousands of rectangles: the
//! drawing routine paints a placeholder rectangle with a reserved colour, which is swapped for
//! the image after plotters has written the SVG.

use std::sync::Once;

use base64::Engine;
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::VizError;

/// The embedded DejaVu Sans (Bitstream Vera licence, `fonts/DejaVuSans-LICENSE.txt`).
static DEJAVU_SANS: &[u8] = include_bytes!("../fonts/DejaVuSans.ttf");

/// The family name every figure asks for.
pub(crate) const FONT: &str = "sans-serif";

static FONTS: Once = Once::new();

fn register_fonts() -> Result<(), VizError> {
    let mut result = Ok(());
    FONTS.call_once(|| {
        for style in [FontStyle::Normal, FontStyle::Bold] {
            if plotters::style::register_font(FONT, style, DEJAVU_SANS).is_err() {
                result = Err(VizError::draw(
                    "font",
                    "the embedded DejaVu Sans did not parse",
                ));
            }
        }
    });
    result
}

/// Output format of a static figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// SVG text (UTF-8 bytes).
    Svg,
    /// PNG image bytes (8-bit RGB).
    Png,
}

impl Format {
    /// The usual file extension (`svg`, `png`).
    pub fn extension(self) -> &'static str {
        match self {
            Self::Svg => "svg",
            Self::Png => "png",
        }
    }
}

/// Where raster layers go: blitted (PNG) or collected for the SVG post-pass.
#[derive(Debug, Default)]
pub(crate) struct Rasters {
    svg: bool,
    pending: Vec<(String, Vec<u8>)>,
}

impl Rasters {
    /// Draws an RGB image (`w × h`, row-major) stretched over the pixel rectangle `rect`.
    pub(crate) fn put<DB: DrawingBackend>(
        &mut self,
        root: &DrawingArea<DB, Shift>,
        figure: &'static str,
        rect: ((i32, i32), (i32, i32)),
        (w, h): (u32, u32),
        rgb: Vec<u8>,
    ) -> Result<(), VizError> {
        let ((x0, y0), (x1, y1)) = rect;
        if self.svg {
            let k = self.pending.len();
            if k > 255 {
                return Err(VizError::draw(figure, "more than 256 raster layers"));
            }
            let sentinel = RGBColor(1, 2, k as u8);
            root.draw(&Rectangle::new([(x0, y0), (x1, y1)], sentinel.filled()))
                .map_err(|e| VizError::draw(figure, e))?;
            self.pending
                .push((format!("fill=\"#0102{k:02X}\""), encode_png(w, h, &rgb)?));
            return Ok(());
        }
        // Plotters blits pixel for pixel: resample to the target size first (nearest).
        let (tw, th) = ((x1 - x0).max(1) as u32, (y1 - y0).max(1) as u32);
        let mut buf = vec![0u8; (tw * th * 3) as usize];
        for ty in 0..th {
            let sy = ((ty as u64 * h as u64) / th as u64) as usize;
            for tx in 0..tw {
                let sx = ((tx as u64 * w as u64) / tw as u64) as usize;
                let s = (sy * w as usize + sx) * 3;
                let d = ((ty * tw + tx) * 3) as usize;
                buf[d..d + 3].copy_from_slice(&rgb[s..s + 3]);
            }
        }
        let elem = BitMapElement::with_owned_buffer((x0, y0), (tw, th), buf)
            .ok_or_else(|| VizError::draw(figure, "raster buffer size"))?;
        root.draw(&elem).map_err(|e| VizError::draw(figure, e))
    }
}

/// A figure's drawing routine, generic over the plotters backend.
pub(crate) trait Drawable {
    /// Short name used in error messages (`3-D`, `top`, ...).
    const NAME: &'static str;
    /// Draws the figure on `root` (already filled white).
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        rasters: &mut Rasters,
    ) -> Result<(), VizError>;
}

/// Renders `fig` at `size` pixels.
pub(crate) fn render<F: Drawable>(
    fig: &F,
    format: Format,
    size: (u32, u32),
) -> Result<Vec<u8>, VizError> {
    if size.0 < 200 || size.1 < 150 || size.0 > 10_000 || size.1 > 10_000 {
        return Err(VizError::invalid(
            "figure size",
            format!("{}x{}", size.0, size.1),
            "between 200x150 and 10000x10000 pixels",
        ));
    }
    register_fonts()?;
    match format {
        Format::Svg => {
            let mut text = String::new();
            let mut rasters = Rasters {
                svg: true,
                pending: Vec::new(),
            };
            {
                let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
                root.fill(&WHITE).map_err(|e| VizError::draw(F::NAME, e))?;
                fig.draw(&root, &mut rasters)?;
                root.present().map_err(|e| VizError::draw(F::NAME, e))?;
            }
            for (needle, png) in rasters.pending {
                text = embed_image(&text, &needle, &png).ok_or_else(|| {
                    VizError::draw(F::NAME, "raster placeholder not found in the SVG")
                })?;
            }
            Ok(text.into_bytes())
        }
        Format::Png => {
            let mut buf = vec![255u8; (size.0 * size.1 * 3) as usize];
            let mut rasters = Rasters::default();
            {
                let root = BitMapBackend::with_buffer(&mut buf, size).into_drawing_area();
                root.fill(&WHITE).map_err(|e| VizError::draw(F::NAME, e))?;
                fig.draw(&root, &mut rasters)?;
                root.present().map_err(|e| VizError::draw(F::NAME, e))?;
            }
            encode_png(size.0, size.1, &buf)
        }
    }
}

/// Swaps the `<rect …/>` carrying `needle` for an `<image>` with the PNG as a data URI.
fn embed_image(svg: &str, needle: &str, png: &[u8]) -> Option<String> {
    let at = svg.find(needle)?;
    let start = svg[..at].rfind("<rect")?;
    let end = at + svg[at..].find("/>")? + 2;
    let tag = &svg[start..end];
    let attr = |name: &str| {
        let k = tag.find(&format!(" {name}=\""))? + name.len() + 3;
        Some(&tag[k..k + tag[k..].find('"')?])
    };
    let (x, y, w, h) = (attr("x")?, attr("y")?, attr("width")?, attr("height")?);
    let data = base64::engine::general_purpose::STANDARD.encode(png);
    Some(format!(
        "{}<image x=\"{x}\" y=\"{y}\" width=\"{w}\" height=\"{h}\" preserveAspectRatio=\"none\" \
         href=\"data:image/png;base64,{data}\"/>{}",
        &svg[..start],
        &svg[end..]
    ))
}

/// Encodes 8-bit RGB pixels as a PNG.
pub(crate) fn encode_png(w: u32, h: u32, rgb: &[u8]) -> Result<Vec<u8>, VizError> {
    let what = || format!("PNG {w}x{h}");
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_compression(png::Compression::Fast);
        let mut writer = enc.write_header().map_err(|e| VizError::Encode {
            what: what(),
            message: e.to_string(),
        })?;
        writer.write_image_data(rgb).map_err(|e| VizError::Encode {
            what: what(),
            message: e.to_string(),
        })?;
    }
    Ok(out)
}

/// A plotters colour from an RGB triple.
pub(crate) fn rgb(c: [u8; 3]) -> RGBColor {
    RGBColor(c[0], c[1], c[2])
}

/// The font at `size` px.
pub(crate) fn font(size: f64) -> TextStyle<'static> {
    (FONT, size).into_font().into()
}

/// Draws `title` centred in a band at the top of `root` and returns the area below it.
pub(crate) fn title_band<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    name: &'static str,
    size_px: f64,
) -> Result<DrawingArea<DB, Shift>, VizError> {
    if title.is_empty() {
        let (_, body) = root.split_vertically(10);
        return Ok(body);
    }
    let band = (size_px * 2.2) as u32;
    let (top, body) = root.split_vertically(band);
    let (w, h) = top.dim_in_pixel();
    let centre = plotters::style::text_anchor::Pos::new(
        plotters::style::text_anchor::HPos::Center,
        plotters::style::text_anchor::VPos::Center,
    );
    top.draw(&Text::new(
        title.to_string(),
        ((w / 2) as i32, (h / 2) as i32),
        font(size_px).pos(centre),
    ))
    .map_err(de(name))?;
    Ok(body)
}

/// What a legend entry shows beside its label.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Swatch {
    /// A line segment.
    Line(RGBColor, u32),
    /// A filled box (translucent colours allowed).
    Box(RGBAColor),
    /// A filled disc.
    Disc(RGBColor),
    /// A filled triangle.
    Triangle(RGBColor),
}

/// Draws a boxed legend with its top-left corner at `at` (pixels of `area`).
pub(crate) fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    name: &'static str,
    at: (i32, i32),
    entries: &[(Swatch, String)],
    size_px: f64,
) -> Result<(), VizError> {
    if entries.is_empty() {
        return Ok(());
    }
    let line_h = (size_px * 1.55) as i32;
    let sw = (size_px * 1.4) as i32;
    let pad = (size_px * 0.6) as i32;
    let style = font(size_px);
    let text_w = entries
        .iter()
        .map(|(_, l)| {
            area.estimate_text_size(l, &style)
                .map(|(w, _)| w as i32)
                .unwrap_or(0)
        })
        .max()
        .unwrap_or(0);
    let (w, h) = (
        pad * 3 + sw + text_w,
        pad * 2 + line_h * entries.len() as i32,
    );
    area.draw(&Rectangle::new(
        [at, (at.0 + w, at.1 + h)],
        WHITE.mix(0.9).filled(),
    ))
    .map_err(de(name))?;
    area.draw(&Rectangle::new(
        [at, (at.0 + w, at.1 + h)],
        BLACK.mix(0.5).stroke_width(1),
    ))
    .map_err(de(name))?;
    let left = plotters::style::text_anchor::Pos::new(
        plotters::style::text_anchor::HPos::Left,
        plotters::style::text_anchor::VPos::Center,
    );
    for (k, (swatch, label)) in entries.iter().enumerate() {
        let cy = at.1 + pad + line_h * k as i32 + line_h / 2;
        let x0 = at.0 + pad;
        let half = (size_px * 0.4) as i32;
        match *swatch {
            Swatch::Line(c, wd) => area.draw(&PathElement::new(
                vec![(x0, cy), (x0 + sw, cy)],
                c.stroke_width(wd),
            )),
            Swatch::Box(c) => area.draw(&Rectangle::new(
                [(x0, cy - half), (x0 + sw, cy + half)],
                c.filled(),
            )),
            Swatch::Disc(c) => area.draw(&Circle::new((x0 + sw / 2, cy), half, c.filled())),
            Swatch::Triangle(c) => area.draw(&TriangleMarker::new(
                (x0 + sw / 2, cy),
                half + 2,
                c.filled(),
            )),
        }
        .map_err(de(name))?;
        area.draw(&Text::new(
            label.clone(),
            (x0 + sw + pad, cy),
            style.clone().pos(left),
        ))
        .map_err(de(name))?;
    }
    Ok(())
}

/// Maps a plotters error to a [`VizError::Draw`] for the figure `name`.
pub(crate) fn de<E: std::fmt::Display>(name: &'static str) -> impl Fn(E) -> VizError {
    move |e| VizError::draw(name, e)
}
