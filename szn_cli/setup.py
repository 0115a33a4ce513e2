from setuptools import find_packages, setup

package_name = 'szn_cli'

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
    description='The szn command line: doctor and the subcommands of every workspace package.',
    license='Apache-2.0',
    # extras_require, not tests_require: with tests_require colcon falls back to unittest
    # and a failing pytest test can look green.
    extras_require={'test': ['pytest']},
    entry_points={
        'console_scripts': [
            'szn = szn_cli.main:main',
        ],
        # Other packages add subcommands here: `name = module` where module defines
        # HELP, add_arguments(parser) and run(args) -> int.
        'szn.commands': [
            'doctor = szn_cli.doctor',
            'bag = szn_cli.bag_cmd',
            'run = szn_cli.run_cmd',
            'launch = szn_cli.launch_cmd',
        ],
    },
)
