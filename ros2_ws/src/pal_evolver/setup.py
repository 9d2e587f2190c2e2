from glob import glob

from setuptools import find_packages, setup

package_name = 'pal_evolver'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml', 'README.md']),
        ('share/' + package_name + '/launch', glob('launch/*.launch.xml')),
        ('share/' + package_name + '/config', glob('config/*.yaml')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='servobot-pal maintainers',
    maintainer_email='maintainers@servobot-pal.dev',
    description=(
        'Cyclic genetic algorithm, two-stage incremental learning, punctuated anytime '
        'learning and its baselines, and the evolve node.'
    ),
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'evolve = pal_evolver.evolve:main',
            'replicate = pal_evolver.replicate:main',
            'compare = pal_evolver.compare:main',
            'fidelity = pal_evolver.fidelity:main',
            'anytime = pal_evolver.anytime_experiment:main',
        ],
    },
)
