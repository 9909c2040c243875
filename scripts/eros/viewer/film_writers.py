"""The films animate writes: MP4 through ffmpeg (H.264, else MPEG-4 part 2) and GIF through
Pillow (one palette for every frame, looping)."""
import shutil
import subprocess
import tempfile

from PIL import Image

from eros.viewer.film_scene import CONTACT_COLOUR, fail


def encoder():
    """libx264 when this ffmpeg has it, else mpeg4; exits when there is no ffmpeg."""
    ffmpeg = shutil.which("ffmpeg")
    if ffmpeg is None:
        fail("ffmpeg not found: an .mp4 needs it (Debian: apt-get install ffmpeg); or write a .gif")
    try:
        listed = subprocess.run([ffmpeg, "-hide_banner", "-encoders"], capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired) as e:
        fail(f"cannot run {ffmpeg}: {e}")
    names = {line.split()[1] for line in listed.stdout.splitlines() if len(line.split()) > 1}
    return ffmpeg, ("libx264" if "libx264" in names else "mpeg4")


class Mp4:
    def __init__(self, path, size, fps, ffmpeg, codec):
        quality = ["-preset", "medium", "-crf", "20"] if codec == "libx264" else ["-q:v", "3"]
        self.command = [ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24",
                        "-s", f"{size[0]}x{size[1]}", "-r", f"{fps:g}", "-i", "-", "-an", "-c:v", codec, *quality,
                        "-threads", "2", "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", path]
        self.errors = tempfile.TemporaryFile()
        self.process = subprocess.Popen(self.command, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                                        stderr=self.errors)

    def _failed(self, what):
        self.errors.seek(0)
        err = self.errors.read().decode(errors="replace").strip()[-1500:]
        return f"ffmpeg {what}" + (f": {err}" if err else "")

    def add(self, rgb):
        try:
            self.process.stdin.write(rgb.tobytes())
        except (BrokenPipeError, OSError):
            self.process.wait()
            raise RuntimeError(self._failed(f"stopped (exit {self.process.returncode})"))

    def close(self):
        try:
            self.process.stdin.close()
        except OSError:
            pass
        code = self.process.wait()
        if code != 0:
            raise RuntimeError(self._failed(f"exited {code}"))

    def abort(self):
        if self.process.poll() is None:
            self.process.kill()
            self.process.wait()


class Gif:
    def __init__(self, path, fps):
        self.path, self.duration = path, int(round(1000 / fps))
        self.frames, self.palette = [], None

    def add(self, rgb):
        image = Image.fromarray(rgb, "RGB")
        if self.palette is None:
            # One palette for every frame (no flicker), from the first frame with the
            # contact colour added: the colours of a frame are those of the whole film.
            probe = Image.new("RGB", (image.width, image.height + 16), CONTACT_COLOUR)
            probe.paste(image, (0, 0))
            self.palette = probe.quantize(colors=255, method=Image.Quantize.MEDIANCUT)
        self.frames.append(image.quantize(palette=self.palette, dither=Image.Dither.NONE))

    def close(self, hold_frames):
        durations = [self.duration] * len(self.frames)
        durations[-1] += hold_frames * self.duration
        self.frames[0].save(self.path, format="GIF", save_all=True, append_images=self.frames[1:],
                            duration=durations, loop=0, optimize=False, disposal=1)

    def abort(self):
        pass
