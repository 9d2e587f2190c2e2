"""Find a package's installed data files (config/*.yaml), with or without an ament install."""
import importlib
import pathlib


def config_file(package: str, name: str) -> pathlib.Path:
    """Path of `config/<name>` of `package`: from its ament share dir, else its source tree."""
    try:
        from ament_index_python.packages import get_package_share_directory
        path = pathlib.Path(get_package_share_directory(package)) / 'config' / name
        if path.exists():
            return path
    except (ImportError, LookupError, ValueError):
        pass
    module = importlib.import_module(package)
    path = pathlib.Path(module.__file__).resolve().parent.parent / 'config' / name
    if not path.exists():
        raise FileNotFoundError(f'{package} has no config file {name!r} (looked in {path.parent})')
    return path
