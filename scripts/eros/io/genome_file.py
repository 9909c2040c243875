"""Genome files, {name, genome, episode}: a genome with the episode settings it was made for
(what `eros eval --genome @FILE` reads and results/ keeps)."""
import json
import math
import os


class GenomeFileError(ValueError):
    """A genome file or entry that cannot be used; the message names the file and the field."""


def _is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def check_genome_entry(entry, where):
    """ENTRY checked and normalised to {name, genome (floats), episode}; GenomeFileError naming WHERE."""
    if not isinstance(entry, dict):
        raise GenomeFileError(f"{where}: must be a JSON object {{\"name\", \"genome\", \"episode\"}}")
    unknown = sorted(set(entry) - {"name", "genome", "episode"})
    if unknown:
        raise GenomeFileError(f"{where}: unknown field(s) {', '.join(unknown)} (expected name, genome, episode)")
    genome = entry.get("genome")
    if not (isinstance(genome, list) and genome and all(_is_number(g) for g in genome)):
        raise GenomeFileError(f"{where}: 'genome' must be a non-empty list of finite numbers, got {json.dumps(genome)[:80]}")
    if not isinstance(entry.get("name", ""), str):
        raise GenomeFileError(f"{where}: 'name' must be a string")
    if not isinstance(entry.get("episode", {}), dict):
        raise GenomeFileError(f"{where}: 'episode' must be a JSON object of episode settings")
    return {"name": entry.get("name") or os.path.splitext(os.path.basename(where))[0],
            "genome": [float(g) for g in genome], "episode": entry.get("episode", {})}


def read_genome_file(path):
    """The checked entry of the genome file PATH; GenomeFileError when it cannot be read or used."""
    try:
        with open(path, encoding="utf-8") as f:
            entry = json.load(f)
    except OSError as e:
        raise GenomeFileError(f"{path}: cannot read: {e.strerror}") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise GenomeFileError(f"{path}: not JSON: {e}") from None
    return check_genome_entry(entry, path)
