"""stdout that also keeps what was printed: the benchmarks' ``--record`` pages are the printed table, verbatim."""


class Tee:
    """Wraps ``out`` (sys.stdout); ``text()`` is everything written through it."""

    def __init__(self, out):
        self.out, self._parts = out, []

    def write(self, s):
        self._parts.append(s)
        return self.out.write(s)

    def flush(self):
        self.out.flush()

    def text(self) -> str:
        return "".join(self._parts)
