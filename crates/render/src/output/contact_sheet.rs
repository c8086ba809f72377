//! Contact sheets: many images in one PNG, in a grid, each with a caption under it, on white,
//! for printing a handout. Text is drawn with plotters in egui's bundled Ubuntu Light font.
//!
//! Layout (all in pixels; see [`Layout`]): a margin all round, an optional title row, then
//! `rows × columns` cells. Each cell is one tile (the image, scaled down to at most
//! [`MAX_TILE_SIDE`] on its long side, and further if the sheet would be too large) with its
//! caption row under it; cells are separated by `gap`.
//!
//! ```text
//! width  = 2·margin + columns·tile_w + (columns − 1)·gap
//! height = 2·margin + title_h + rows·(tile_h + caption_h) + (rows − 1)·gap
//! ```

use std::path::Path;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::write_png_rgb8;
use lightlab_model::files::WriteError;

/// Longest side of a tile on the sheet; larger images are scaled down.
pub const MAX_TILE_SIDE: u32 = 512;
/// Largest sheet side, pixels.
pub const MAX_SHEET_SIDE: u32 = 8192;
/// Largest sheet, pixels.
pub const MAX_SHEET_PIXELS: u64 = 40_000_000;
/// Most columns.
pub const MAX_COLUMNS: u32 = 64;

/// One image for the sheet: tightly packed RGB8, row-major from the top-left pixel.
#[derive(Clone, Debug)]
pub struct Tile {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// `width·height·3` bytes.
    pub rgb: Vec<u8>,
    /// The text under the image (cut with "…" where it is too wide).
    pub caption: String,
}

/// A finished sheet: tightly packed RGB8.
#[derive(Clone, Debug)]
pub struct Sheet {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// `width·height·3` bytes.
    pub rgb: Vec<u8>,
}

/// Why a contact sheet could not be made or written.
#[derive(Debug, thiserror::Error)]
pub enum ContactSheetError {
    /// No images were given.
    #[error("a contact sheet needs at least one image")]
    Empty,
    /// Zero or too many columns.
    #[error("{0} columns: allowed 1 to {MAX_COLUMNS}")]
    Columns(u32),
    /// The images are not all the same size, or a buffer does not match its size.
    #[error("image {index} is {width}x{height} with {bytes} bytes; every image must be {expected_w}x{expected_h} RGB8")]
    TileSize {
        /// 0-based image index.
        index: usize,
        /// Its width.
        width: u32,
        /// Its height.
        height: u32,
        /// Its buffer length.
        bytes: usize,
        /// The first image's width.
        expected_w: u32,
        /// The first image's height.
        expected_h: u32,
    },
    /// Even with the smallest tiles the sheet is too large.
    #[error(
        "{count} images in {columns} columns do not fit a contact sheet of at most {MAX_SHEET_SIDE} pixels a side and {MAX_SHEET_PIXELS} pixels in all; use more or fewer columns"
    )]
    TooLarge {
        /// Number of images.
        count: usize,
        /// Columns asked for.
        columns: u32,
    },
    /// Drawing the text failed.
    #[error("cannot draw the captions: {0}")]
    Draw(String),
    /// Writing the PNG failed.
    #[error(transparent)]
    Write(#[from] WriteError),
}

/// Whether a sheet has a title row above its grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TitleRow {
    /// A title row above the grid.
    Shown,
    /// No title row.
    Omitted,
}

impl TitleRow {
    /// [`TitleRow::Shown`] for a title, [`TitleRow::Omitted`] for none.
    pub fn of(title: Option<&str>) -> Self {
        match title {
            Some(_) => TitleRow::Shown,
            None => TitleRow::Omitted,
        }
    }
}

/// Where everything goes on a sheet. Build it with [`Layout::fit`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    /// Number of images.
    pub count: usize,
    /// Columns of the grid.
    pub columns: u32,
    /// Rows of the grid: `ceil(count / columns)`.
    pub rows: u32,
    /// Tile (scaled image) width.
    pub tile_w: u32,
    /// Tile height.
    pub tile_h: u32,
    /// Height of the caption row under each tile.
    pub caption_h: u32,
    /// Caption font size.
    pub caption_px: u32,
    /// Height of the title row (0 without a title).
    pub title_h: u32,
    /// Title font size.
    pub title_px: u32,
    /// Border all round.
    pub margin: u32,
    /// Space between cells.
    pub gap: u32,
    /// Sheet width.
    pub width: u32,
    /// Sheet height.
    pub height: u32,
}

/// The default number of columns for `count` images: `ceil(√count)`, so the grid is about square.
pub fn default_columns(count: usize) -> u32 {
    let mut c = 1u32;
    while (c as usize) * (c as usize) < count {
        c += 1;
    }
    c.min(MAX_COLUMNS)
}

impl Layout {
    /// The layout for `count` images of `image_w`×`image_h` in `columns` columns (fewer when
    /// there are fewer images), with a title row when `title` is [`TitleRow::Shown`]. The tiles are the
    /// images scaled to at most [`MAX_TILE_SIDE`] on the long side, then shrunk further
    /// until the sheet fits [`MAX_SHEET_SIDE`] and [`MAX_SHEET_PIXELS`].
    pub fn fit(
        count: usize,
        image_w: u32,
        image_h: u32,
        columns: u32,
        title: TitleRow,
    ) -> Result<Layout, ContactSheetError> {
        if count == 0 || image_w == 0 || image_h == 0 {
            return Err(ContactSheetError::Empty);
        }
        if columns == 0 || columns > MAX_COLUMNS {
            return Err(ContactSheetError::Columns(columns));
        }
        let long = image_w.max(image_h) as f64;
        let mut scale = (MAX_TILE_SIDE as f64 / long).min(1.0);
        loop {
            let tw = ((image_w as f64 * scale).round() as u32).max(1);
            let th = ((image_h as f64 * scale).round() as u32).max(1);
            let l = Layout::with_tile(count, tw, th, columns, title);
            if l.width <= MAX_SHEET_SIDE
                && l.height <= MAX_SHEET_SIDE
                && l.width as u64 * l.height as u64 <= MAX_SHEET_PIXELS
            {
                return Ok(l);
            }
            if tw.max(th) <= 16 {
                return Err(ContactSheetError::TooLarge { count, columns });
            }
            scale *= 0.9;
        }
    }

    fn with_tile(count: usize, tile_w: u32, tile_h: u32, columns: u32, title: TitleRow) -> Layout {
        let columns = columns.min(count.min(u32::MAX as usize) as u32).max(1);
        let rows = count.div_ceil(columns as usize).min(u32::MAX as usize) as u32;
        let caption_px = (tile_w / 20).clamp(12, 22);
        let caption_h = caption_px * 2;
        let title_px = caption_px * 3 / 2;
        let title_h = match title {
            TitleRow::Shown => title_px * 2,
            TitleRow::Omitted => 0,
        };
        let margin = (tile_w / 16).clamp(12, 32);
        let gap = margin / 2;
        let sat = |x: u64| x.min(u32::MAX as u64) as u32;
        let width = sat(2 * margin as u64 + columns as u64 * tile_w as u64 + (columns as u64 - 1) * gap as u64);
        let height = sat(2 * margin as u64
            + title_h as u64
            + rows as u64 * (tile_h + caption_h) as u64
            + (rows as u64).saturating_sub(1) * gap as u64);
        Layout {
            count,
            columns,
            rows,
            tile_w,
            tile_h,
            caption_h,
            caption_px,
            title_h,
            title_px,
            margin,
            gap,
            width,
            height,
        }
    }

    /// Top-left corner of tile `index` (0-based, row by row).
    pub fn tile_origin(&self, index: usize) -> (u32, u32) {
        let col = (index % self.columns as usize) as u32;
        let row = (index / self.columns as usize) as u32;
        let x = self.margin + col * (self.tile_w + self.gap);
        let y = self.margin + self.title_h + row * (self.tile_h + self.caption_h + self.gap);
        (x, y)
    }
}

impl Tile {
    /// This tile scaled to `width`×`height` (area-weighted, so fine detail averages instead
    /// of aliasing); unchanged when it already has that size. Scaling early keeps memory low
    /// when many large images go on one sheet (use [`Layout::fit`]'s `tile_w`, `tile_h`).
    pub fn scaled(self, width: u32, height: u32) -> Tile {
        if self.width == width && self.height == height {
            return self;
        }
        let rgb = match image::RgbImage::from_raw(self.width, self.height, self.rgb) {
            Some(img) => image::imageops::resize(&img, width, height, image::imageops::FilterType::Triangle).into_raw(),
            None => vec![0; width as usize * height as usize * 3],
        };
        Tile {
            width,
            height,
            rgb,
            caption: self.caption,
        }
    }
}

/// Draws the sheet: the tiles of `tiles` (all the same size) in `columns` columns, each
/// caption centred under its tile, and `title` across the top if given.
pub fn make(tiles: &[Tile], columns: u32, title: Option<&str>) -> Result<Sheet, ContactSheetError> {
    let first = tiles.first().ok_or(ContactSheetError::Empty)?;
    for (index, t) in tiles.iter().enumerate() {
        if t.width != first.width || t.height != first.height || t.rgb.len() != t.width as usize * t.height as usize * 3
        {
            return Err(ContactSheetError::TileSize {
                index,
                width: t.width,
                height: t.height,
                bytes: t.rgb.len(),
                expected_w: first.width,
                expected_h: first.height,
            });
        }
    }
    let title = title.map(str::trim).filter(|t| !t.is_empty());
    let l = Layout::fit(tiles.len(), first.width, first.height, columns, TitleRow::of(title))?;
    let (w, h) = (l.width as usize, l.height as usize);
    let mut rgb = vec![255u8; w * h * 3];
    let border = [170u8, 170, 170];
    for (i, t) in tiles.iter().enumerate() {
        let scaled;
        let px = if t.width == l.tile_w && t.height == l.tile_h {
            &t.rgb
        } else {
            scaled = t.clone().scaled(l.tile_w, l.tile_h);
            &scaled.rgb
        };
        let (x0, y0) = l.tile_origin(i);
        let (x0, y0) = (x0 as usize, y0 as usize);
        let (tw, th) = (l.tile_w as usize, l.tile_h as usize);
        for row in 0..th {
            let dst = ((y0 + row) * w + x0) * 3;
            rgb[dst..dst + tw * 3].copy_from_slice(&px[row * tw * 3..(row + 1) * tw * 3]);
        }
        // A one-pixel grey frame just outside the tile, so dark and white images both read.
        let mut put = |x: usize, y: usize| {
            if x < w && y < h {
                rgb[(y * w + x) * 3..(y * w + x) * 3 + 3].copy_from_slice(&border);
            }
        };
        for x in x0.saturating_sub(1)..=x0 + tw {
            put(x, y0.wrapping_sub(1));
            put(x, y0 + th);
        }
        for y in y0.saturating_sub(1)..=y0 + th {
            put(x0.wrapping_sub(1), y);
            put(x0 + tw, y);
        }
    }
    draw_text(&mut rgb, &l, tiles, title).map_err(ContactSheetError::Draw)?;
    Ok(Sheet {
        width: l.width,
        height: l.height,
        rgb,
    })
}

fn draw_text(rgb: &mut [u8], l: &Layout, tiles: &[Tile], title: Option<&str>) -> Result<(), String> {
    let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, epaint_default_fonts::UBUNTU_LIGHT);
    let root = BitMapBackend::with_buffer(rgb, (l.width, l.height)).into_drawing_area();
    let ink = RGBColor(30, 30, 30);
    if let Some(t) = title {
        let style = TextStyle::from(("sans-serif", l.title_px as f64).into_font())
            .color(&ink)
            .pos(Pos::new(HPos::Left, VPos::Center));
        let text = fit_text(&root, t, &style, l.width.saturating_sub(2 * l.margin))?;
        root.draw(&Text::new(
            text,
            (l.margin as i32, (l.margin + l.title_h / 2) as i32),
            style,
        ))
        .map_err(|e| e.to_string())?;
    }
    let style = TextStyle::from(("sans-serif", l.caption_px as f64).into_font())
        .color(&ink)
        .pos(Pos::new(HPos::Center, VPos::Center));
    for (i, t) in tiles.iter().enumerate() {
        let (x, y) = l.tile_origin(i);
        let text = fit_text(&root, &t.caption, &style, l.tile_w)?;
        let at = ((x + l.tile_w / 2) as i32, (y + l.tile_h + l.caption_h / 2 + 1) as i32);
        root.draw(&Text::new(text, at, style.clone()))
            .map_err(|e| e.to_string())?;
    }
    root.present().map_err(|e| e.to_string())
}

/// `text`, cut at a character boundary and ended with "…" so that it is at most `max_w` wide.
fn fit_text<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    text: &str,
    style: &TextStyle,
    max_w: u32,
) -> Result<String, String> {
    let width = |s: &str| {
        area.estimate_text_size(s, style)
            .map(|(w, _)| w)
            .map_err(|e| e.to_string())
    };
    if width(text)? <= max_w {
        return Ok(text.to_string());
    }
    let chars: Vec<char> = text.chars().collect();
    for n in (0..chars.len()).rev() {
        let s: String = chars[..n].iter().collect::<String>().trim_end().to_string() + "…";
        if width(&s)? <= max_w {
            return Ok(s);
        }
    }
    Ok(String::new())
}

/// [`make`], then writes the sheet to `path` atomically (see [`write_png_rgb8`]).
pub fn write(path: &Path, tiles: &[Tile], columns: u32, title: Option<&str>) -> Result<Sheet, ContactSheetError> {
    let sheet = make(tiles, columns, title)?;
    write_png_rgb8(path, sheet.width, sheet.height, &sheet.rgb)?;
    Ok(sheet)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tile(w: u32, h: u32, v: u8, caption: &str) -> Tile {
        Tile {
            width: w,
            height: h,
            rgb: vec![v; (w * h * 3) as usize],
            caption: caption.into(),
        }
    }

    #[test]
    fn layout_follows_the_formula() {
        let l = Layout::fit(10, 256, 192, 4, TitleRow::Shown).expect("fits");
        assert_eq!((l.columns, l.rows, l.tile_w, l.tile_h), (4, 3, 256, 192));
        assert_eq!(l.width, 2 * l.margin + 4 * 256 + 3 * l.gap);
        assert_eq!(l.height, 2 * l.margin + l.title_h + 3 * (192 + l.caption_h) + 2 * l.gap);
        // Fewer images than columns: the grid narrows.
        assert_eq!(Layout::fit(2, 64, 64, 5, TitleRow::Omitted).expect("fits").columns, 2);
        // Large images are scaled down on the sheet.
        let big = Layout::fit(4, 2048, 1024, 2, TitleRow::Omitted).expect("fits");
        assert_eq!((big.tile_w, big.tile_h), (512, 256));
        assert_eq!(default_columns(1), 1);
        assert_eq!(default_columns(9), 3);
        assert_eq!(default_columns(10), 4);
    }

    #[test]
    fn huge_grids_shrink_or_are_refused() {
        let l = Layout::fit(64 * 64, 512, 512, 64, TitleRow::Omitted).expect("shrinks");
        assert!(l.width <= MAX_SHEET_SIDE && l.height <= MAX_SHEET_SIDE && l.tile_w < 512);
        assert!(matches!(
            Layout::fit(100_000, 512, 512, 1, TitleRow::Omitted),
            Err(ContactSheetError::TooLarge { .. })
        ));
        assert!(matches!(
            Layout::fit(3, 8, 8, 0, TitleRow::Omitted),
            Err(ContactSheetError::Columns(0))
        ));
        assert!(matches!(make(&[], 3, None), Err(ContactSheetError::Empty)));
    }

    #[test]
    fn tiles_and_captions_are_drawn() {
        let tiles = vec![
            tile(100, 80, 0, "1. Black"),
            tile(100, 80, 200, "2. A very long caption that cannot possibly fit"),
        ];
        let s = make(&tiles, 2, Some("Title")).expect("draws");
        let l = Layout::fit(2, 100, 80, 2, TitleRow::Shown).expect("fits");
        assert_eq!((s.width, s.height), (l.width, l.height));
        let px = |x: u32, y: u32| &s.rgb[((y * s.width + x) * 3) as usize..((y * s.width + x) * 3 + 3) as usize];
        let (x0, y0) = l.tile_origin(0);
        assert_eq!(px(x0 + 50, y0 + 40), [0, 0, 0]);
        let (x1, y1) = l.tile_origin(1);
        assert_eq!(px(x1 + 50, y1 + 40), [200, 200, 200]);
        // Some ink in each caption row, none spilling past the sheet.
        for (x, y) in [(x0, y0), (x1, y1)] {
            let dark = (y + l.tile_h + 1..y + l.tile_h + l.caption_h)
                .flat_map(|yy| (x..x + l.tile_w).map(move |xx| (xx, yy)))
                .filter(|&(xx, yy)| px(xx, yy)[0] < 128)
                .count();
            assert!(dark > 10, "caption at {x},{y}: {dark} dark pixels");
        }
        let mismatched = vec![tile(100, 80, 0, "a"), tile(90, 80, 0, "b")];
        assert!(matches!(
            make(&mismatched, 2, None),
            Err(ContactSheetError::TileSize { index: 1, .. })
        ));
    }
}
