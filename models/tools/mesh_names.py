"""Mesh names as models/train/meshes.txt and scripts/painter_gallery.py write them: a path
relative to the repository, or `cgal:FILE` for a mesh of Debian's libcgal-demo data, taken out of
its archive once into a cache folder.

    import mesh_names                     # with models/tools on sys.path
    path = mesh_names.resolve_mesh("cgal:cow.off", cache)
"""
import os
import sys
import tarfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CGAL_DATA = "/usr/share/doc/libcgal-dev/data.tar.gz"


def resolve_mesh(name, cache):
    """The file of mesh `name`; a cgal: mesh is extracted into `cache` when it is not there yet."""
    if not name.startswith("cgal:"):
        return os.path.join(ROOT, name)
    member = "data/meshes/" + name[len("cgal:"):]
    target = os.path.join(cache, member)
    if not os.path.exists(target):
        if not os.path.exists(CGAL_DATA):
            sys.exit(f"{CGAL_DATA} is missing: install libcgal-demo (scripts/bootstrap.sh does)")
        with tarfile.open(CGAL_DATA) as tar:
            tar.extract(member, cache)
    return target
