"""ViewerError: what the replay, the dashboard and the animation raise for anything a user
can get wrong (a file that is not a trace, a missing three.js, a folder that cannot be
written); the message names the file and says why."""


class ViewerError(Exception):
    """A trace, a file or a dependency the replay cannot use; the message says which and why."""
