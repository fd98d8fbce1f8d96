"""Project exceptions. Library code raises these with a message a user can act on;
only the CLI turns them into a one-line error and an exit code."""


class KittiLangError(Exception):
    """Base class for every error kitti-lang reports to a user."""


class DataError(KittiLangError):
    """A data file or folder is missing, unreadable or inconsistent.

    The message names the file and the problem."""

    def __init__(self, path, problem: str):
        self.path = str(path)
        self.problem = problem
        super().__init__(f"{self.path}: {problem}")

    def __reduce__(self):  # picklable, so that it travels back from worker processes and Ray tasks as itself
        return (self.__class__, (self.path, self.problem))


class ConfigError(KittiLangError):
    """A configuration file or option is invalid."""


class ModelError(KittiLangError):
    """A model checkpoint is missing or does not fit the code."""
