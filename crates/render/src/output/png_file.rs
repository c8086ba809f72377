//! PNG files, written atomically: from one buffer, or band by band while a renderer is still
//! filling the rest of the image.

use std::collections::BTreeMap;
use std::io::{BufWriter, Write};
use std::path::Path;

use lightlab_model::files::WriteError;

/// Writes tightly packed RGB8 pixels to `path` as PNG, atomically (temporary file in the same
/// folder, then renamed), so a failure never leaves a half-written image.
pub fn write_png_rgb8(path: &Path, width: u32, height: u32, rgb: &[u8]) -> Result<(), WriteError> {
    if rgb.len() as u64 != width as u64 * height as u64 * 3 {
        return Err(write_error(path, "pixel buffer size mismatch".into()));
    }
    atomically(path, |out| {
        write_png_stream(out, width, height, |png| png.write_all(rgb).map_err(|e| e.to_string()))
    })
}

/// [`write_png_rgb8`] for an image that arrives in bands of whole rows, in any order and from
/// any thread: `render` is handed a sink to call as `sink(first_row, rgb_rows)` (as
/// [`crate::cpu::render_rgb8_banded`] does), and the file is encoded, in row order, on a thread
/// of its own while the later bands are still being made. The bytes are those
/// [`write_png_rgb8`] writes for the whole image. Fails, leaving no file, if a band does not
/// fit the image or rows are missing when `render` returns.
pub fn write_png_rgb8_banded(
    path: &Path,
    width: u32,
    height: u32,
    render: impl FnOnce(&(dyn Fn(u32, Vec<u8>) + Sync)),
) -> Result<(), WriteError> {
    let row_bytes = width as usize * 3;
    atomically(path, |out| {
        std::thread::scope(|scope| {
            let (tx, rx) = std::sync::mpsc::channel::<(u32, Vec<u8>)>();
            let encoder = scope.spawn(move || {
                write_png_stream(out, width, height, |png| {
                    // Bands wait here until every row above them is written.
                    let mut waiting = BTreeMap::new();
                    let (mut next, mut failed) = (0u32, None::<String>);
                    for (row, rgb) in rx {
                        if failed.is_some() {
                            continue; // drain, so the renderer never blocks
                        }
                        if rgb.is_empty() || rgb.len() % row_bytes != 0 || row < next || waiting.contains_key(&row) {
                            failed = Some(format!(
                                "a band at row {row} of {} bytes does not fit the image",
                                rgb.len()
                            ));
                            continue;
                        }
                        waiting.insert(row, rgb);
                        while let Some(rgb) = waiting.remove(&next) {
                            next += (rgb.len() / row_bytes) as u32;
                            if next > height {
                                failed = Some(format!("rows beyond the image's {height}"));
                            } else if let Err(e) = png.write_all(&rgb) {
                                failed = Some(e.to_string());
                            }
                        }
                    }
                    match failed {
                        Some(e) => Err(e),
                        None if next != height => Err(format!("only {next} of {height} rows were rendered")),
                        None => Ok(()),
                    }
                })
            });
            render(&move |row, rgb| {
                // A send fails only once the encoder has stopped, and then it has its error.
                let _ = tx.send((row, rgb));
            });
            encoder
                .join()
                .unwrap_or_else(|_| Err("the PNG encoder stopped unexpectedly".into()))
        })
    })
}

fn write_error(path: &Path, message: String) -> WriteError {
    WriteError::Write {
        path: path.to_path_buf(),
        message,
    }
}

/// The most image data one IDAT chunk holds.
const IDAT_BYTES: usize = 1 << 18;

/// Writes a `width × height` RGB8 PNG to `out`, the rows (top first) written by `rows` into the
/// stream it is given, with the settings `image`'s PNG encoder defaults to (fast deflate,
/// adaptive filter).
fn write_png_stream<W: Write>(
    out: W,
    width: u32,
    height: u32,
    rows: impl FnOnce(&mut png::StreamWriter<'_, W>) -> Result<(), String>,
) -> Result<(), String> {
    let mut encoder = png::Encoder::new(out, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Fast);
    encoder.set_filter(png::Filter::Adaptive);
    let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
    let mut stream = writer.stream_writer_with_size(IDAT_BYTES).map_err(|e| e.to_string())?;
    rows(&mut stream)?;
    stream.finish().map_err(|e| e.to_string())?;
    writer.finish().map_err(|e| e.to_string())
}

/// Runs `write` on a temporary file beside the destination, then renames it over the
/// destination (see [`lightlab_model::files::atomic`]); on any failure the destination is left as it was.
fn atomically(
    path: &Path,
    write: impl FnOnce(&mut BufWriter<&mut std::fs::File>) -> Result<(), String>,
) -> Result<(), WriteError> {
    lightlab_model::files::write_atomically(path, ".png", write)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pixels(width: u32, height: u32) -> Vec<u8> {
        (0..width * height * 3).map(|i| (i * 7 % 251) as u8).collect()
    }

    /// Bands out of order, from several threads, give the file the whole buffer gives.
    #[test]
    fn banded_writes_the_same_file_in_any_order() {
        let dir = tempfile::tempdir().unwrap();
        let (w, h, band) = (37u32, 53u32, 16u32);
        let rgb = pixels(w, h);
        let whole = dir.path().join("whole.png");
        write_png_rgb8(&whole, w, h, &rgb).unwrap();
        let banded = dir.path().join("banded.png");
        write_png_rgb8_banded(&banded, w, h, |sink| {
            let rows: Vec<u32> = (0..h).step_by(band as usize).rev().collect();
            std::thread::scope(|s| {
                for r in rows {
                    let rgb = &rgb;
                    s.spawn(move || {
                        let end = (r + band).min(h);
                        sink(r, rgb[(r * w * 3) as usize..(end * w * 3) as usize].to_vec());
                    });
                }
            });
        })
        .unwrap();
        assert_eq!(std::fs::read(&whole).unwrap(), std::fs::read(&banded).unwrap());
        let back = image::open(&banded).unwrap().to_rgb8();
        assert_eq!(back.as_raw(), &rgb);
    }

    /// Missing rows, a band that does not fit and a repeated band are errors, and leave
    /// neither the file nor a temporary one.
    #[test]
    fn banded_refuses_missing_and_misfit_bands() {
        let dir = tempfile::tempdir().unwrap();
        let (w, h) = (8u32, 4u32);
        let rgb = pixels(w, h);
        let row = |r: u32| rgb[(r * w * 3) as usize..((r + 1) * w * 3) as usize].to_vec();
        type Render<'a> = Box<dyn Fn(&(dyn Fn(u32, Vec<u8>) + Sync)) + 'a>;
        let cases: [(&str, Render); 3] = [
            ("only 3 of 4 rows", Box::new(|s| (0..3).for_each(|r| s(r, row(r))))),
            ("does not fit", Box::new(|s| s(0, vec![1, 2, 3]))),
            (
                "does not fit",
                Box::new(|s| (0..4).chain([1]).for_each(|r| s(r, row(r)))),
            ),
        ];
        for (want, render) in cases {
            let path = dir.path().join("x.png");
            let e = write_png_rgb8_banded(&path, w, h, |s| render(s))
                .unwrap_err()
                .to_string();
            assert!(e.contains(want) && e.contains("x.png"), "{e}");
            assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0, "{e}");
        }
    }
}
