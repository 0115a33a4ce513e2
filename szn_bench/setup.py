from setuptools import find_packages, setup

package_name = 'szn_bench'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='SZN-MPC maintainers',
    maintainer_email='maintainers@szn-mpc.dev',
    description='Experiment harnesses: the navigation benchmark (ROM and MuJoCo), the '
                'walking benchmark and envelope search, the model-error GP fit, safety '
                'metrics, tracker and bag benchmarks.',
    license='Apache-2.0',
    extras_require={'test': ['pytest']},
    entry_points={
        'szn.commands': [
            'bench = szn_bench.bench_cmd',
            'walk-test = szn_bench.walking.walk_test_cmd',
            'train-gp = szn_bench.walking.train_gp_cmd',
        ],
    },
)
