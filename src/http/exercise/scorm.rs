//! The SCORM 1.2 package of an exercise: a manifest with one SCO, a page that frames this
//! server's play page for the learner the LMS names, and the script that reports the score
//! to the LMS (`static/exercise/scorm.js`, as it is).

use crate::http::endpoints::embed::escape_attribute as escaped;
use std::io::{Cursor, Write};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// The manifest: SCORM 1.2, one organization of one item, launching `index.html`.
pub fn manifest(title: &str) -> String {
    let title = escaped(title);
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="bangbang-exercise" version="1.0"
          xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
          xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
          xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
          xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="bangbang">
    <organization identifier="bangbang">
      <title>{title}</title>
      <item identifier="exercise" identifierref="sco" isvisible="true">
        <title>{title}</title>
        <adlcp:masteryscore>100</adlcp:masteryscore>
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="sco" type="webcontent" adlcp:scormtype="sco" href="index.html">
      <file href="index.html"/>
      <file href="scorm.js"/>
    </resource>
  </resources>
</manifest>
"#
    )
}

/// The SCO's page: it names the play page in `data-play`; scorm.js frames it.
pub fn index_html(title: &str, play_url: &str) -> String {
    format!(
        r#"<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<style>html, body {{ margin: 0; height: 100%; }} iframe {{ display: block; border: 0; width: 100%; height: 100%; }}</style>
</head>
<body data-play="{play}">
<noscript>This exercise needs JavaScript: open <a href="{play}">{title}</a>.</noscript>
<script src="scorm.js"></script>
</body>
</html>
"#,
        title = escaped(title),
        play = escaped(play_url),
    )
}

/// The zip: stored (no compression, the files are small), with a fixed date so that
/// the same exercise gives the same bytes.
pub fn package(title: &str, play_url: &str, script: &[u8]) -> zip::result::ZipResult<Vec<u8>> {
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Stored)
        .last_modified_time(DateTime::default());
    let mut zip = ZipWriter::new(Cursor::new(Vec::new()));
    for (name, bytes) in [
        ("imsmanifest.xml", manifest(title).as_bytes()),
        ("index.html", index_html(title, play_url).as_bytes()),
        ("scorm.js", script),
    ] {
        zip.start_file(name, options)?;
        zip.write_all(bytes)?;
    }
    Ok(zip.finish()?.into_inner())
}
