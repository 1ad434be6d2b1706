# Installs the python package llama_description (catkin_python_setup in CMakeLists.txt): helpers
# of this package's scripts that other packages' scripts use too.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["llama_description"], package_dir={"": "python"}))
