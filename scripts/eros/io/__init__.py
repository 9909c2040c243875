"""Reading what eros writes: JSON-lines files (also while they grow), run events, traces, genome files."""
from eros.io.events import fig8_parts, fitness_weights, run_genes
from eros.io.genome_file import check_genome_entry, GenomeFileError, read_genome_file
from eros.io.jsonlines import read_json_lines
from eros.io.trace import TraceError, parse_trace, read_trace

__all__ = ["fig8_parts", "fitness_weights", "run_genes", "check_genome_entry", "GenomeFileError", "read_genome_file", "read_json_lines", "TraceError", "parse_trace", "read_trace"]
