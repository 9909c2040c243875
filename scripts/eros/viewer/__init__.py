"""The viewer: a trace as one self-contained 3D page (replay), the live dashboard of running
evolutions (dashboard), a trace as a GIF or MP4 (animate), and what they share (page,
assets: the JavaScript and CSS in static/, three.js from Debian's libjs-three)."""
