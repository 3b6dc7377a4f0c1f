<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr">
<context>
    <name>FirmwareBox</name>
    <message>
        <location filename="../app/firmwarebox.cpp" line="29" />
        <location filename="../app/firmwarebox.cpp" line="119" />
        <source>none was built or installed with it</source>
        <translation>aucune n'a été compilée ni installée avec elle</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="105" />
        <source>Firmware</source>
        <translation>Firmware</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="106" />
        <source>Uno's &amp;USB port:</source>
        <translation>Port &amp;USB de l'Uno :</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="107" />
        <source>The Uno's USB serial port (usually /dev/ttyACM0), not the Bluetooth link</source>
        <translation>Le port série USB de l'Uno (en général /dev/ttyACM0), pas la liaison Bluetooth</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="108" />
        <source>The Uno's USB port</source>
        <translation>Le port USB de l’Uno</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="109" />
        <source>Before flashing: unplug the HC-06 from D0/D1 (it shares the Uno's serial line and the flash fails while it is there), and connect the Uno with its USB cable. The arm goes limp while the Uno restarts: rest it on the table.</source>
        <translation>Avant de flasher : débranchez le HC-06 de D0/D1 (il partage la ligne série de l'Uno et le flashage échoue tant qu'il y est branché), et reliez l'Uno par son câble USB. Le bras se relâche pendant que l'Uno redémarre : posez-le sur la table.</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="112" />
        <source>Flash &amp;now</source>
        <translation>Flasher mai&amp;ntenant</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="113" />
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="115" />
        <source>This console carries firmware %1 (%2 bytes).</source>
        <translation>Cette console contient le firmware %1 (%2 octets).</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="116" />
        <source>of unknown version</source>
        <translation>de version inconnue</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="119" />
        <source>This console carries no firmware image: %1.</source>
        <translation>Cette console ne contient aucune image de firmware : %1.</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="121" />
        <source>This console carries no firmware image: %1</source>
        <translation>Cette console ne contient aucune image de firmware : %1</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="134" />
        <source>The robot runs firmware %1, older than the %2 this console carries. Update it: connect the Uno by USB and press "Update the robot's firmware".</source>
        <translation>Le robot utilise le firmware %1, plus ancien que le %2 que contient cette console. Mettez-le à jour : reliez l'Uno en USB et appuyez sur « Mettre à jour le firmware du robot ».</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="139" />
        <source>The robot runs firmware %1, the same as this console's.</source>
        <translation>Le robot utilise le firmware %1, le même que celui de cette console.</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="142" />
        <source>The robot runs firmware %1, newer than the %2 this console carries: update the console, not the robot.</source>
        <translation>Le robot utilise le firmware %1, plus récent que le %2 que contient cette console : mettez à jour la console, pas le robot.</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="146" />
        <source>The robot runs firmware %1.</source>
        <translation>Le robot utilise le firmware %1.</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="147" />
        <source>Connect to the robot to compare its firmware with this console's.</source>
        <translation>Connectez-vous au robot pour comparer son firmware avec celui de cette console.</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="152" />
        <source>&amp;Update the robot's firmware...</source>
        <translation>&amp;Mettre à jour le firmware du robot...</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="152" />
        <source>&amp;Flash the Uno...</source>
        <translation>&amp;Flasher l'Uno...</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="177" />
        <source>Waiting for the Uno's bootloader...</source>
        <translation>En attente du bootloader de l'Uno...</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="186" />
        <source>Writing the firmware... %1%</source>
        <translation>Écriture du firmware... %1 %</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="188" />
        <source>Verifying... %1%</source>
        <translation>Vérification... %1 %</translation>
    </message>
    <message>
        <location filename="../app/firmwarebox.cpp" line="196" />
        <source>Firmware %1 written and verified. Plug the HC-06 back in and connect to the robot.</source>
        <translation>Firmware %1 écrit et vérifié. Rebranchez le HC-06 et connectez-vous au robot.</translation>
    </message>
</context>
<context>
    <name>FirmwareImage</name>
    <message>
        <location filename="../core/firmwareimage.cpp" line="57" />
        <source>no firmware image was named</source>
        <translation>aucune image de firmware n'a été indiquée</translation>
    </message>
    <message>
        <location filename="../core/firmwareimage.cpp" line="62" />
        <source>cannot read %1: %2</source>
        <translation>impossible de lire %1 : %2</translation>
    </message>
    <message>
        <location filename="../core/firmwareimage.cpp" line="86" />
        <source>%1, line %2: not an Intel HEX record</source>
        <translation>%1, ligne %2 : ce n'est pas un enregistrement Intel HEX</translation>
    </message>
    <message>
        <location filename="../core/firmwareimage.cpp" line="94" />
        <source>%1 is larger than the Uno's 32,256 bytes of flash</source>
        <translation>%1 dépasse les 32 256 octets de mémoire flash de l'Uno</translation>
    </message>
    <message>
        <location filename="../core/firmwareimage.cpp" line="107" />
        <source>%1 holds no complete image</source>
        <translation>%1 ne contient aucune image complète</translation>
    </message>
</context>
<context>
    <name>RobotState</name>
    <message>
        <location filename="../app/robotstate.cpp" line="48" />
        <source>No robot</source>
        <translation>Aucun robot</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="49" />
        <location filename="../app/robotstate.cpp" line="90" />
        <source>Ready</source>
        <translation>Prêt</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="50" />
        <source>Moving</source>
        <translation>En mouvement</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="51" />
        <location filename="../app/robotstate.cpp" line="242" />
        <source>At the mouth</source>
        <translation>À la bouche</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="52" />
        <source>Held</source>
        <translation>En pause</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="53" />
        <source>Fault</source>
        <translation>Défaut</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="87" />
        <source>Starting up: rising slowly to rest</source>
        <translation>Démarrage : remonte lentement au repos</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="92" />
        <source>Ready, at rest</source>
        <translation>Prêt, au repos</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="94" />
        <source>Ready, away from rest: an order starts from here; Home takes it to rest</source>
        <translation>Prêt, hors de la position de repos : une demande part d'ici ; la commande Home le ramène au repos</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="96" />
        <source>Jogging</source>
        <translation>Déplacement manuel</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="97" />
        <source>Moving to a pose</source>
        <translation>Vers une pose</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="99" />
        <source>Scooping food</source>
        <translation>Prend de la nourriture</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="99" />
        <source>Scooping %1</source>
        <translation>Prend : %1</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="102" />
        <source>Carrying to the mouth</source>
        <translation>Vers la bouche</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="102" />
        <source>Carrying %1 to the mouth</source>
        <translation>Apporte %1 à la bouche</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="104" />
        <source>Approaching the mouth slowly</source>
        <translation>S'approche lentement de la bouche</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="105" />
        <source>At the mouth, waiting for the person</source>
        <translation>À la bouche, attend la personne</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="106" />
        <source>Eating: waiting until the person draws back</source>
        <translation>Repas : attend que la personne recule</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="107" />
        <source>Returning to rest</source>
        <translation>Retour au repos</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="109" />
        <source>Held where it stopped. Resume continues, any other command starts afresh.</source>
        <translation>En pause là où il s'est arrêté. Reprendre poursuit, toute autre commande repart de zéro.</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="113" />
        <source>Unknown state</source>
        <translation>État inconnu</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="115" />
        <source>Fault: the distance sensor does not answer, so the arm will not go to the mouth</source>
        <translation>Défaut : le capteur de distance ne répond pas, le bras n'ira donc pas à la bouche</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="117" />
        <source>It uses the factory poses: nothing of its own is kept on it yet (a new robot), or its memory was damaged</source>
        <translation>Il utilise les poses d'usine : rien de propre n'y est encore enregistré (robot neuf), ou sa mémoire a été endommagée</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="172" />
        <source>Robot state: %1</source>
        <translation>État du robot : %1</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="194" />
        <source>Time to the mouth</source>
        <translation>Temps jusqu'à la bouche</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="241" />
        <source>Scoop</source>
        <translation>Ramassage</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="241" />
        <source>Carry</source>
        <translation>Transport</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="242" />
        <source>Approach</source>
        <translation>Approche</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="243" />
        <source>Eat</source>
        <translation>Repas</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="243" />
        <source>Return</source>
        <translation>Retour</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="264" />
        <source>%1 (in progress)</source>
        <translation>%1 (en cours)</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="271" />
        <source>At the mouth in about %1 s</source>
        <translation>À la bouche dans environ %1 s</translation>
    </message>
    <message>
        <location filename="../app/robotstate.cpp" line="273" />
        <source>No spoonful under way</source>
        <translation>Aucune cuillerée en cours</translation>
    </message>
</context>
<context>
    <name>spoonful</name>
    <message>
        <location filename="../core/speechaudio.cpp" line="57" />
        <source>No microphone: the system lists no audio input device. Plug one in, and check that the sound server runs (PulseAudio, or PipeWire with pipewire-pulse) and that the input is not muted.</source>
        <translation>Aucun microphone : le système ne liste aucun périphérique d'entrée audio. Branchez-en un, et vérifiez que le serveur de son fonctionne (PulseAudio, ou PipeWire avec pipewire-pulse) et que l'entrée n'est pas coupée.</translation>
    </message>
    <message>
        <location filename="../core/speechaudio.cpp" line="141" />
        <source>This console was built without Qt Multimedia, so it cannot use a microphone: install qt6-multimedia-dev and build it again.</source>
        <translation>Cette console a été compilée sans Qt Multimedia, elle ne peut donc pas utiliser de microphone : installez qt6-multimedia-dev et recompilez-la.</translation>
    </message>
</context>
<context>
    <name>spoonful::ArmGeometry</name>
    <message>
        <location filename="../core/armgeometry.cpp" line="27" />
        <source>base</source>
        <translation>base</translation>
    </message>
    <message>
        <location filename="../core/armgeometry.cpp" line="28" />
        <source>shoulder</source>
        <translation>épaule</translation>
    </message>
    <message>
        <location filename="../core/armgeometry.cpp" line="29" />
        <source>elbow</source>
        <translation>coude</translation>
    </message>
    <message>
        <location filename="../core/armgeometry.cpp" line="30" />
        <source>wrist pitch</source>
        <translation>inclinaison du poignet</translation>
    </message>
    <message>
        <location filename="../core/armgeometry.cpp" line="31" />
        <source>wrist roll</source>
        <translation>rotation du poignet</translation>
    </message>
    <message>
        <location filename="../core/armgeometry.cpp" line="32" />
        <source>gripper</source>
        <translation>pince</translation>
    </message>
    <message>
        <location filename="../core/armgeometry.cpp" line="43" />
        <source>(%1, %2, %3)%4</source>
        <translation>(%1, %2, %3)%4</translation>
    </message>
</context>
<context>
    <name>spoonful::BluetoothLink</name>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="96" />
        <source>No Bluetooth address given: choose the robot's module (an HC-06) from the paired devices.</source>
        <translation>Aucune adresse Bluetooth indiquée : choisissez le module du robot (un HC-06) parmi les appareils appairés.</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="101" />
        <source>This computer has no Bluetooth adapter (or it is switched off). Plug in a Bluetooth adapter or switch Bluetooth on, then try again; a USB cable to the robot works too.</source>
        <translation>Cet ordinateur n'a pas d'adaptateur Bluetooth (ou il est éteint). Branchez un adaptateur Bluetooth ou activez le Bluetooth, puis réessayez ; un câble USB vers le robot convient aussi.</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="106" />
        <source>Bluetooth is switched off on this computer. Switch it on (in the system settings, or: bluetoothctl power on), then try again.</source>
        <translation>Le Bluetooth est désactivé sur cet ordinateur. Activez-le (dans les réglages du système, ou : bluetoothctl power on), puis réessayez.</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="113" />
        <source>Pair the HC-06 first (PIN 1234 by default): in the system's Bluetooth settings, or with bluetoothctl: scan on, pair %1, trust %1. Then try again.</source>
        <translation>Appairez d'abord le HC-06 (code PIN 1234 par défaut) : dans les réglages Bluetooth du système, ou avec bluetoothctl : scan on, pair %1, trust %1. Puis réessayez.</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="168" />
        <source>The Bluetooth link to %1 was lost: out of range, switched off, or the robot was reset.</source>
        <translation>La liaison Bluetooth avec %1 a été perdue : hors de portée, éteint, ou le robot a redémarré.</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="171" />
        <source>%1 closed the connection at once: is a phone connected to it? (The HC-06 takes one connection at a time.)</source>
        <translation>%1 a fermé la connexion aussitôt : un téléphone y est-il connecté ? (Le HC-06 n'accepte qu'une connexion à la fois.)</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="193" />
        <source>The Bluetooth link to %1 was lost (%2): out of range, switched off, or the robot was reset.</source>
        <translation>La liaison Bluetooth avec %1 a été perdue (%2) : hors de portée, éteint, ou le robot a redémarré.</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="199" />
        <source>%1 Channel %2, where the HC-06 serves, did not answer either (%3).</source>
        <translation>%1 Le canal %2, celui du HC-06, n’a pas répondu non plus (%3).</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="213" />
        <source>Bluetooth refused the connection to %1 (%2). If your user may not use Bluetooth, add yourself to the bluetooth group: sudo usermod -aG bluetooth $USER, then log in again. If the HC-06 refused the PIN, remove it from the paired devices and pair again (PIN 1234 by default).</source>
        <translation>Le Bluetooth a refusé la connexion à %1 (%2). Si votre utilisateur n'a pas le droit d'utiliser le Bluetooth, ajoutez-vous au groupe bluetooth : sudo usermod -aG bluetooth $USER, puis reconnectez-vous. Si le HC-06 a refusé le code PIN, retirez-le des appareils appairés et appairez-le de nouveau (code PIN 1234 par défaut).</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="220" />
        <source>%1 refused the pairing (%2): remove it from the paired devices and pair again with its PIN (1234 by default).</source>
        <translation>%1 a refusé l'appairage (%2) : retirez-le des appareils appairés et appairez-le de nouveau avec son code PIN (1234 par défaut).</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="225" />
        <source>No answer from %1: is the robot switched on, within about 10 m, and not connected to a phone? (The HC-06 takes one connection at a time.)</source>
        <translation>Pas de réponse de %1 : le robot est-il allumé, à moins de 10 m environ, et sans téléphone connecté ? (Le HC-06 n'accepte qu'une connexion à la fois.)</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="230" />
        <source>%1 offers no serial port service: is it the robot's Bluetooth module (an HC-06)? Switch the robot off and on and try again.</source>
        <translation>%1 ne propose aucun service de port série : est-ce bien le module Bluetooth du robot (un HC-06) ? Éteignez et rallumez le robot, puis réessayez.</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="235" />
        <source>BlueZ says %1 is not available (%2): switch the robot off and on, make sure no phone is connected to it, and try again.</source>
        <translation>BlueZ indique que %1 n'est pas disponible (%2) : éteignez et rallumez le robot, vérifiez qu'aucun téléphone n'y est connecté, puis réessayez.</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="238" />
        <source>Could not connect to %1: %2.</source>
        <translation>Impossible de se connecter à %1 : %2.</translation>
    </message>
    <message numerus="yes">
        <location filename="../core/bluetoothlink.cpp" line="265" />
        <source>%1 offers no serial port service (service discovery found %n service(s), none a serial port): is it the robot's Bluetooth module (an HC-06)?</source>
        <translation>
            <numerusform>%1 ne propose aucun service de port série (la recherche de services a trouvé %n service, qui n'est pas un port série) : est-ce bien le module Bluetooth du robot (un HC-06) ?</numerusform>
            <numerusform>%1 ne propose aucun service de port série (la recherche de services a trouvé %n services, aucun n'est un port série) : est-ce bien le module Bluetooth du robot (un HC-06) ?</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="277" />
        <source>Could not find the serial port service of %1 (%2): is the robot switched on and within range?</source>
        <translation>Service de port série de %1 introuvable (%2) : le robot est-il allumé et à portée ?</translation>
    </message>
    <message>
        <location filename="../core/bluetoothlink.cpp" line="297" />
        <source>No answer from %1 within %2 s: is the robot switched on, within about 10 m, and not connected to a phone?</source>
        <translation>Pas de réponse de %1 en %2 s : le robot est-il allumé, à moins de 10 m environ, et sans téléphone connecté ?</translation>
    </message>
</context>
<context>
    <name>spoonful::BluezPairing</name>
    <message>
        <location filename="../core/bluezpairing.cpp" line="160" />
        <source>The system's message bus (D-Bus) is not reachable, so Bluetooth cannot be used: log in to a desktop session, or start dbus.</source>
        <translation>Le bus de messages du système (D-Bus) est inaccessible, le Bluetooth ne peut donc pas être utilisé : ouvrez une session de bureau, ou démarrez dbus.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="201" />
        <source>This computer has no Bluetooth adapter that BlueZ can use: plug one in, or unblock it with 'rfkill unblock bluetooth'.</source>
        <translation>Cet ordinateur n'a aucun adaptateur Bluetooth que BlueZ puisse utiliser : branchez-en un, ou débloquez-le avec 'rfkill unblock bluetooth'.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="211" />
        <location filename="../core/bluezpairing.cpp" line="227" />
        <location filename="../core/bluezpairing.cpp" line="315" />
        <source>Bluetooth is switched off: turn it on in the system's settings (or 'bluetoothctl power on'), then pair again.</source>
        <translation>Le Bluetooth est désactivé : activez-le dans les réglages du système (ou 'bluetoothctl power on'), puis appairez de nouveau.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="224" />
        <source>The robot %1 is not in range, or has not been found yet: switch it on (the module's light blinks), bring it within a few metres and search again.</source>
        <translation>Le robot %1 est hors de portée, ou n'a pas encore été trouvé : allumez-le (le voyant du module clignote), rapprochez-le à quelques mètres et relancez la recherche.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="237" />
        <source>The console could not offer its pairing agent on D-Bus (%1).</source>
        <translation>La console n'a pas pu proposer son agent d'appairage sur D-Bus (%1).</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="261" />
        <source>Paired with the robot %1.</source>
        <translation>Appairé avec le robot %1.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="301" />
        <source>The robot refused the PIN %1. The HC-06's factory PIN is 1234; if it was changed at set-up, type that one.</source>
        <translation>Le robot a refusé le code PIN %1. Le code PIN d'usine du HC-06 est 1234 ; s'il a été changé lors de l'installation, saisissez celui-là.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="304" />
        <source>Pairing was cancelled before the robot answered: try again.</source>
        <translation>L'appairage a été annulé avant que le robot ne réponde : réessayez.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="309" />
        <source>The robot did not answer: check that it is switched on (the module's light blinks) and within a few metres, then pair again.</source>
        <translation>Le robot n'a pas répondu : vérifiez qu'il est allumé (le voyant du module clignote) et à quelques mètres, puis appairez de nouveau.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="312" />
        <source>Another pairing with the robot is under way (perhaps in the system's Bluetooth settings): finish or cancel it, then pair again.</source>
        <translation>Un autre appairage avec le robot est en cours (peut-être dans les réglages Bluetooth du système) : terminez-le ou annulez-le, puis appairez de nouveau.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="319" />
        <source>The Bluetooth service (BlueZ) is not running: install the 'bluez' package and start it with 'sudo systemctl start bluetooth'.</source>
        <translation>Le service Bluetooth (BlueZ) ne fonctionne pas : installez le paquet 'bluez' et démarrez-le avec 'sudo systemctl start bluetooth'.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="322" />
        <source>This user may not pair Bluetooth devices: log in at the computer's own screen, or ask the administrator to allow it.</source>
        <translation>Cet utilisateur n'a pas le droit d'appairer des appareils Bluetooth : ouvrez une session sur l'écran de l'ordinateur lui-même, ou demandez à l'administrateur de l'autoriser.</translation>
    </message>
    <message>
        <location filename="../core/bluezpairing.cpp" line="324" />
        <source>Pairing failed: %1 (%2).</source>
        <translation>L'appairage a échoué : %1 (%2).</translation>
    </message>
</context>
<context>
    <name>spoonful::ConsoleModel</name>
    <message>
        <location filename="../core/consolelibrary.cpp" line="63" />
        <source>My robot</source>
        <translation>Mon robot</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="76" />
        <source>not created: no robot is connected to take the values from</source>
        <translation>non créé : aucun robot n'est connecté pour en récupérer les valeurs</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="83" />
        <source>not created: no profile is open to copy</source>
        <translation>non créé : aucun profil n'est ouvert pour être copié</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="98" />
        <source>not created: a profile needs a name</source>
        <translation>non créé : un profil doit avoir un nom</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="126" />
        <location filename="../core/consolelibrary.cpp" line="145" />
        <location filename="../core/consolelibrary.cpp" line="161" />
        <location filename="../core/consolelibrary.cpp" line="177" />
        <location filename="../core/consolelibrary.cpp" line="196" />
        <location filename="../core/consolelibrary.cpp" line="224" />
        <location filename="../core/consolelibrary.cpp" line="233" />
        <location filename="../core/consolemodel.cpp" line="67" />
        <source>no profile is open</source>
        <translation>aucun profil n'est ouvert</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="128" />
        <source>a profile needs a name</source>
        <translation>un profil doit avoir un nom</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="147" />
        <source>not a numeric setting</source>
        <translation>ce n'est pas un réglage numérique</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="163" />
        <location filename="../core/consolemodel.cpp" line="159" />
        <source>there is no such bowl</source>
        <translation>ce bol n'existe pas</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="166" />
        <location filename="../core/consolelibrary.cpp" line="184" />
        <location filename="../core/consolemodel.cpp" line="186" />
        <source>Food %1: %2</source>
        <translation>Aliment %1 : %2</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="198" />
        <location filename="../core/consolemodel.cpp" line="105" />
        <source>there is no such pose slot</source>
        <translation>cet emplacement de pose n'existe pas</translation>
    </message>
    <message>
        <location filename="../core/consolelibrary.cpp" line="231" />
        <location filename="../core/consolemodel.cpp" line="65" />
        <location filename="../core/consolemodel.cpp" line="103" />
        <location filename="../core/consolemodel.cpp" line="164" />
        <location filename="../core/consolemodel.cpp" line="179" />
        <source>no robot is connected</source>
        <translation>aucun robot n'est connecté</translation>
    </message>
    <message>
        <location filename="../core/consolemodel.cpp" line="69" />
        <source>an upload is already under way</source>
        <translation>un envoi est déjà en cours</translation>
    </message>
    <message>
        <location filename="../core/consolemodel.cpp" line="108" />
        <source>the arm is still moving: wait until it holds still</source>
        <translation>le bras bouge encore : attendez qu'il soit immobile</translation>
    </message>
    <message>
        <location filename="../core/consolemodel.cpp" line="122" />
        <location filename="../core/consolemodel.cpp" line="204" />
        <location filename="../core/consolemodel.cpp" line="220" />
        <source>the connection is gone</source>
        <translation>la connexion est perdue</translation>
    </message>
    <message>
        <location filename="../core/consolemodel.cpp" line="125" />
        <source>the robot refused: %1</source>
        <translation>le robot a refusé : %1</translation>
    </message>
    <message>
        <location filename="../core/consolemodel.cpp" line="132" />
        <source>%1 (the pose was put back)</source>
        <translation>%1 (la pose précédente a été rétablie)</translation>
    </message>
    <message>
        <location filename="../core/consolemodel.cpp" line="145" />
        <source>taught, but the profile was not saved: %1</source>
        <translation>pose mémorisée, mais le profil n'a pas été enregistré : %1</translation>
    </message>
    <message>
        <location filename="../core/consolemodel.cpp" line="227" />
        <source>Food %1: the robot refused a stand-in name on the way to the new names: %2</source>
        <translation>Aliment %1 : le robot a refusé un nom provisoire en route vers les nouveaux noms : %2</translation>
    </message>
    <message>
        <location filename="../core/consolemodel.cpp" line="229" />
        <source>Food %1: the robot refused: %2</source>
        <translation>Aliment %1 : le robot a refusé : %2</translation>
    </message>
</context>
<context>
    <name>spoonful::FirmwareFlasher</name>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="122" />
        <source>avrdude said nothing for %1 s, so it was stopped: the Uno stopped answering on %2 (unplugged?). Plug it in again and flash once more.</source>
        <translation>avrdude n’a rien dit pendant %1 s, il a donc été arrêté : l’Uno ne répond plus sur %2 (débranché ?). Rebranchez-le et flashez à nouveau.</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="127" />
        <source>Flashing was cancelled. The Uno may hold a partly written image: flash it again before using the robot.</source>
        <translation>Le flashage a été annulé. L'Uno contient peut-être une image partiellement écrite : flashez-le de nouveau avant d'utiliser le robot.</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="178" />
        <source>The console has no firmware image to flash (%1). Build it with firmware/avr/build.sh or install the console with its firmware.</source>
        <translation>La console n'a aucune image de firmware à flasher (%1). Compilez-la avec firmware/avr/build.sh ou installez la console avec son firmware.</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="180" />
        <source>none found</source>
        <translation>aucune trouvée</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="182" />
        <source>avrdude is not installed (or "%1" cannot be run). Install it with: sudo apt-get install avrdude</source>
        <translation>avrdude n'est pas installé (ou « %1 » ne peut pas être exécuté). Installez-le avec : sudo apt-get install avrdude</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="185" />
        <source>There is no serial port %1. Plug the Uno in with its USB cable and choose its port (usually /dev/ttyACM0).</source>
        <translation>Le port série %1 n'existe pas. Branchez l'Uno avec son câble USB et choisissez son port (en général /dev/ttyACM0).</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="188" />
        <source>%1 is in use by another program (a serial monitor, the Arduino IDE, ModemManager). Close it and flash again.</source>
        <translation>%1 est utilisé par un autre programme (un moniteur série, l'IDE Arduino, ModemManager). Fermez-le et flashez de nouveau.</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="191" />
        <source>No permission to open %1. Add yourself to the dialout group: sudo usermod -aG dialout $USER, then log out and in again.</source>
        <translation>Pas le droit d'ouvrir %1. Ajoutez-vous au groupe dialout : sudo usermod -aG dialout $USER, puis déconnectez-vous et reconnectez-vous.</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="194" />
        <source>The Uno's bootloader did not answer on %1. Flash over the USB cable, not the Bluetooth link; unplug the HC-06 from D0/D1 (it shares the serial line); if it still fails, press the Uno's reset button just as flashing starts.</source>
        <translation>Le bootloader de l'Uno n'a pas répondu sur %1. Flashez par le câble USB, pas par la liaison Bluetooth ; débranchez le HC-06 de D0/D1 (il partage la ligne série) ; si cela échoue encore, appuyez sur le bouton reset de l'Uno juste au début du flashage.</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="201" />
        <source>The flash did not verify: what was read back differs from the image%1. Flash again; if it keeps failing at the same place, the Uno's flash may be worn out.</source>
        <translation>La vérification du flashage a échoué : ce qui a été relu diffère de l'image%1. Flashez de nouveau ; si l'échec se reproduit au même endroit, la mémoire flash de l'Uno est peut-être usée.</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="203" />
        <source> (first at byte %1)</source>
        <translation> (première différence à l'octet %1)</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="216" />
        <source>avrdude failed (exit code %1): %2</source>
        <translation>avrdude a échoué (code de sortie %1) : %2</translation>
    </message>
    <message>
        <location filename="../core/firmwareflasher.cpp" line="216" />
        <source>no output</source>
        <translation>aucune sortie</translation>
    </message>
</context>
<context>
    <name>spoonful::FoodNames</name>
    <message>
        <location filename="../core/foodnames.cpp" line="60" />
        <source>Every bowl needs a name: the person orders food by its name</source>
        <translation>Chaque bol a besoin d’un nom : la personne demande l’aliment par son nom</translation>
    </message>
    <message>
        <location filename="../core/foodnames.cpp" line="63" />
        <source>A food name has at most %1 characters</source>
        <translation>Un nom d’aliment a au plus %1 caractères</translation>
    </message>
    <message>
        <location filename="../core/foodnames.cpp" line="66" />
        <source>A food name holds only letters (accented ones too), spaces and hyphens, with no space at either end</source>
        <translation>Un nom d’aliment ne contient que des lettres (accentuées comprises), des espaces et des traits d’union, sans espace au début ni à la fin</translation>
    </message>
    <message>
        <location filename="../core/foodnames.cpp" line="70" />
        <source>A food name needs at least one letter</source>
        <translation>Un nom d’aliment doit contenir au moins une lettre</translation>
    </message>
    <message>
        <location filename="../core/foodnames.cpp" line="72" />
        <source>"%1" is heard as a command (stop or resume): a bowl with it in its name could stop the arm or be served by a resume</source>
        <translation>« %1 » s’entend comme un ordre (arrêter ou reprendre) : un bol avec ce mot dans son nom pourrait arrêter le bras ou être servi par un « reprendre »</translation>
    </message>
    <message>
        <location filename="../core/foodnames.cpp" line="77" />
        <source>"%1" is heard as a negation ("no", "sin", "sans" ...): the robot never serves a phrase with it, so nobody could order this bowl</source>
        <translation>« %1 » s’entend comme une négation (« no », « sin », « sans »...) : le robot ne sert jamais une phrase qui le contient, personne ne pourrait donc demander ce bol</translation>
    </message>
    <message>
        <location filename="../core/foodnames.cpp" line="82" />
        <source>Bowl %1 has this name already: the person could not say which bowl they want</source>
        <translation>Le bol %1 a déjà ce nom : la personne ne pourrait pas dire quel bol elle veut</translation>
    </message>
    <message>
        <location filename="../core/foodnames.cpp" line="120" />
        <source>"%1" cannot be in a food name (letters, accented ones too, spaces and hyphens only)</source>
        <translation>« %1 » ne peut pas figurer dans un nom d’aliment (lettres, accentuées comprises, espaces et traits d’union uniquement)</translation>
    </message>
    <message>
        <location filename="../core/foodnames.cpp" line="136" />
        <source>A food name cannot start with a space</source>
        <translation>Un nom d’aliment ne peut pas commencer par une espace</translation>
    </message>
    <message>
        <location filename="../core/foodnames.cpp" line="143" />
        <source>A food name cannot end with a space</source>
        <translation>Un nom d’aliment ne peut pas finir par une espace</translation>
    </message>
</context>
<context>
    <name>spoonful::Hc06Setup</name>
    <message>
        <location filename="../core/hc06setup.cpp" line="193" />
        <source>The module answers at %1 baud (%2 commands).</source>
        <translation>Le module répond à %1 bauds (commandes %2).</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="195" />
        <source>original</source>
        <translation>d'origine</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="195" />
        <source>CR LF</source>
        <translation>CR LF</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="200" />
        <source>The module did not answer at any baud rate. Check that it is not connected over Bluetooth (its light must blink, not glow), that its TX goes to the adapter's RX and its RX to the adapter's TX, and that it has power (docs/hc06.md).</source>
        <translation>Le module n'a répondu à aucun débit. Vérifiez qu'il n'est pas connecté par Bluetooth (son voyant doit clignoter, pas rester allumé), que son TX va au RX de l'adaptateur et son RX au TX de l'adaptateur, et qu'il est alimenté (docs/hc06.md).</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="224" />
        <source>The module did not say its version.</source>
        <translation>Le module n'a pas indiqué sa version.</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="228" />
        <source>Module firmware: %1.</source>
        <translation>Firmware du module : %1.</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="243" />
        <source>The module is now called "%1"; phones see the new name after searching again.</source>
        <translation>Le module s'appelle maintenant « %1 » ; les téléphones voient le nouveau nom après une nouvelle recherche.</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="245" />
        <source>The module did not take the name (it answered "%1").</source>
        <translation>Le module n'a pas accepté le nom (il a répondu « %1 »).</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="261" />
        <source>The PIN is changed. Pair again with the new PIN: computers and phones paired before must forget the robot first.</source>
        <translation>Le code PIN est changé. Appairez de nouveau avec le nouveau code PIN : les ordinateurs et les téléphones appairés auparavant doivent d'abord oublier le robot.</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="263" />
        <source>The module did not take the PIN (it answered "%1").</source>
        <translation>Le module n'a pas accepté le code PIN (il a répondu « %1 »).</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="280" />
        <source>The module did not take %1 baud (it answered "%2").</source>
        <translation>Le module n'a pas accepté %1 bauds (il a répondu « %2 »).</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="292" />
        <source>The module took %1 baud but does not answer at it: detect it again.</source>
        <translation>Le module a accepté %1 bauds mais ne répond pas à ce débit : détectez-le de nouveau.</translation>
    </message>
    <message>
        <location filename="../core/hc06setup.cpp" line="297" />
        <source>The module now talks at %1 baud. The robot's firmware must use the same rate (SPOONFUL_BAUD, 9600 unless it was built otherwise).</source>
        <translation>Le module communique maintenant à %1 bauds. Le firmware du robot doit utiliser le même débit (SPOONFUL_BAUD, 9600 sauf s'il a été compilé autrement).</translation>
    </message>
</context>
<context>
    <name>spoonful::Jog</name>
    <message>
        <location filename="../core/armjog.cpp" line="20" />
        <source>the calibration is not valid (each direction must be +1 or -1, each offset within -180 to 180 degrees)</source>
        <translation>le calibrage n'est pas valide (chaque sens doit valoir +1 ou -1, chaque décalage être compris entre -180 et 180 degrés)</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="26" />
        <source>the jog step is not a number</source>
        <translation>le pas de déplacement n'est pas un nombre</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="38" />
        <source>the spoon tip cannot go to %1 with the spoon at %2: that is out of the arm's reach</source>
        <translation>la pointe de la cuillère ne peut pas atteindre %1 avec la cuillère inclinée à %2 : c'est hors de portée du bras</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="43" />
        <source>the spoon tip cannot go to %1 with the spoon at %2: the %3 would be outside its limits</source>
        <translation>la pointe de la cuillère ne peut pas atteindre %1 avec la cuillère inclinée à %2 : l'articulation « %3 » sortirait de ses limites</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="48" />
        <source>the spoon tip cannot go to %1 with the spoon at %2: no pose within the joint limits gets there</source>
        <translation>la pointe de la cuillère ne peut pas atteindre %1 avec la cuillère inclinée à %2 : aucune pose dans les limites des articulations n'y parvient</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="78" />
        <source>the spoon tip strays %1%2 from the straight line</source>
        <translation>la pointe de la cuillère s'écarte de %1%2 de la ligne droite</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="81" />
        <source>the wrist or elbow moves %1%3 for a %2%3 step</source>
        <translation>le poignet ou le coude se déplace de %1%3 pour un pas de %2%3</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="84" />
        <source>the arm would have to swing to get there (%1): jog in smaller steps</source>
        <translation>le bras devrait faire un grand mouvement pour y arriver (%1) : déplacez-le par pas plus petits</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="93" />
        <source>at %1 of the jog %2</source>
        <translation>à %1 du déplacement, %2</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="114" />
        <location filename="../core/armjog.cpp" line="136" />
        <source>the jog step or the calibration is not valid</source>
        <translation>le pas de déplacement ou le calibrage n'est pas valide</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="122" />
        <source>the spoon tip is straight above or below the mouth pose's tip: there is no horizontal direction towards the mouth</source>
        <translation>la pointe de la cuillère est juste au-dessus ou au-dessous de celle de la pose de la bouche : il n'y a pas de direction horizontale vers la bouche</translation>
    </message>
    <message>
        <location filename="../core/armjog.cpp" line="149" />
        <source>there is no horizontal direction to move sideways to</source>
        <translation>il n'y a pas de direction horizontale pour se déplacer de côté</translation>
    </message>
</context>
<context>
    <name>spoonful::LinkConfig</name>
    <message>
        <location filename="../core/linkconfig.cpp" line="54" />
        <source>The simulated robot's speed must be above 0 and at most %1 (1 is real time), not %2.</source>
        <translation>La vitesse du robot simulé doit être supérieure à 0 et au plus égale à %1 (1 correspond au temps réel), et non %2.</translation>
    </message>
    <message>
        <location filename="../core/linkconfig.cpp" line="62" />
        <source>No serial port given: choose the robot's port (such as /dev/ttyACM0 or /dev/rfcomm0).</source>
        <translation>Aucun port série indiqué : choisissez le port du robot (par ex. /dev/ttyACM0 ou /dev/rfcomm0).</translation>
    </message>
    <message>
        <location filename="../core/linkconfig.cpp" line="66" />
        <source>%1 is not a baud rate for the serial port: the robot speaks at 9600.</source>
        <translation>%1 n'est pas un débit valable pour le port série : le robot communique à 9600 bauds.</translation>
    </message>
    <message>
        <location filename="../core/linkconfig.cpp" line="73" />
        <source>"%1" is not a Bluetooth address: it is written like 98:D3:31:FB:12:34.</source>
        <translation>« %1 » n'est pas une adresse Bluetooth : elle s'écrit comme 98:D3:31:FB:12:34.</translation>
    </message>
    <message>
        <location filename="../core/linkconfig.cpp" line="79" />
        <source>Unknown kind of link.</source>
        <translation>Type de liaison inconnu.</translation>
    </message>
</context>
<context>
    <name>spoonful::MicrophoneInput</name>
    <message>
        <location filename="../core/speechaudio.cpp" line="101" />
        <source>The microphone "%1" did not start (error %2).</source>
        <translation>Le microphone « %1 » n'a pas démarré (erreur %2).</translation>
    </message>
    <message>
        <location filename="../core/speechaudio.cpp" line="114" />
        <source>The microphone stopped (error %1).</source>
        <translation>Le microphone s'est arrêté (erreur %1).</translation>
    </message>
</context>
<context>
    <name>spoonful::PathCheck</name>
    <message>
        <location filename="../core/pathcheck.cpp" line="42" />
        <source>the elbow</source>
        <translation>le coude</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="43" />
        <source>the wrist</source>
        <translation>le poignet</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="44" />
        <source>the spoon tip</source>
        <translation>la pointe de la cuillère</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="87" />
        <source>the %1 servo is at %2, outside its limits %3-%4</source>
        <translation>le servo « %1 » est à %2, hors de ses limites %3-%4</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="94" />
        <source>%1 is %2%3 below the table</source>
        <translation>%1 est à %2%3 sous la table</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="99" />
        <source>the spoon tilts %1 from level while carrying food (tolerance %2)</source>
        <translation>la cuillère penche de %1 par rapport à l'horizontale pendant le transport de nourriture (tolérance %2)</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="126" />
        <source>the calibration is not valid</source>
        <translation>le calibrage n'est pas valide</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="133" />
        <source>the table height or the pitch tolerance is not valid</source>
        <translation>la hauteur de la table ou la tolérance d'inclinaison n'est pas valide</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="138" />
        <source>there are no poses to check</source>
        <translation>il n'y a aucune pose à vérifier</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="142" />
        <source>pose %1</source>
        <translation>pose %1</translation>
    </message>
    <message>
        <location filename="../core/pathcheck.cpp" line="156" />
        <source>segment %1 (%2 -&gt; %3) at %4: %5</source>
        <translation>segment %1 (%2 -&gt; %3) à %4 : %5</translation>
    </message>
</context>
<context>
    <name>spoonful::Profile</name>
    <message>
        <location filename="../core/profile.cpp" line="39" />
        <location filename="../core/profile.cpp" line="228" />
        <location filename="../core/profilereader.cpp" line="216" />
        <source>setting %1</source>
        <translation>réglage %1</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="43" />
        <source>%1: %2 is not %3</source>
        <translation>%1 : %2 n'est pas %3</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="47" />
        <source>%1: %2 is outside %3 to %4</source>
        <translation>%1 : %2 est hors de la plage %3 à %4</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="31" />
        <source> or </source>
        <comment>between the values a setting allows: 1 or -1</comment>
        <translation> ou </translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="158" />
        <location filename="../core/profile.cpp" line="223" />
        <location filename="../core/profilereader.cpp" line="138" />
        <source>pose %1</source>
        <translation>pose %1</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="162" />
        <source>%1: joint %2 is %3, beyond %4</source>
        <translation>%1 : l'articulation %2 est à %3, au-delà de %4</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="168" />
        <source>%1: joint %2 is %3, below %4</source>
        <translation>%1 : l'articulation %2 est à %3, en dessous de %4</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="175" />
        <source>%1: refused by the firmware's pose check</source>
        <translation>%1 : refusée par la vérification des poses du firmware</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="184" />
        <source>food %1: "%2" is not a food name (up to %3 of a-z, space and -, no space at either end)</source>
        <translation>aliment %1 : « %2 » n'est pas un nom d'aliment (jusqu'à %3 caractères parmi a-z, espace et -, sans espace au début ni à la fin)</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="196" />
        <source>food %1: "%2": %3</source>
        <translation>aliment %1 : « %2 » : %3</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="213" />
        <source>(no name)</source>
        <translation>(sans nom)</translation>
    </message>
    <message>
        <location filename="../core/profile.cpp" line="236" />
        <source>food %1</source>
        <translation>aliment %1</translation>
    </message>
    <message>
        <location filename="../core/profilejson.cpp" line="56" />
        <source>not valid JSON at line %1, column %2 (byte %3): %4</source>
        <translation>JSON non valide à la ligne %1, colonne %2 (octet %3) : %4</translation>
    </message>
    <message>
        <location filename="../core/profilejson.cpp" line="98" />
        <source>empty file</source>
        <translation>fichier vide</translation>
    </message>
    <message>
        <location filename="../core/profilejson.cpp" line="102" />
        <source>%1 bytes, too large to be a profile (at most %2)</source>
        <translation>%1 octets, trop gros pour être un profil (au plus %2)</translation>
    </message>
    <message>
        <location filename="../core/profilejson.cpp" line="116" />
        <source>expected a JSON object at the top, found a list</source>
        <translation>un objet JSON était attendu au premier niveau, une liste a été trouvée</translation>
    </message>
    <message>
        <location filename="../core/profilejson.cpp" line="125" />
        <source>schema: missing (a profile says which schema it follows)</source>
        <translation>schema : introuvable (un profil indique quel schéma il suit)</translation>
    </message>
    <message>
        <location filename="../core/profilejson.cpp" line="133" />
        <source>schema %1 is newer than this console reads (up to %2): open it with a newer Spoonful</source>
        <translation>le schéma %1 est plus récent que ce que cette console sait lire (jusqu'à %2) : ouvrez-le avec une version plus récente de Spoonful</translation>
    </message>
    <message>
        <location filename="../core/profilejson.cpp" line="142" />
        <source>schema %1 is no profile schema</source>
        <translation>le schéma %1 n'est pas un schéma de profil</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="27" />
        <source>null</source>
        <translation>null</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="28" />
        <source>true/false</source>
        <translation>true/false</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="29" />
        <source>a number</source>
        <translation>un nombre</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="30" />
        <source>a string</source>
        <translation>un texte</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="31" />
        <source>a list</source>
        <translation>une liste</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="32" />
        <source>an object</source>
        <translation>un objet</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="33" />
        <source>nothing</source>
        <translation>rien</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="46" />
        <source>%1unknown key "%2" (it would be lost on saving)</source>
        <translation>%1clé inconnue « %2 » (elle serait perdue à l'enregistrement)</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="59" />
        <location filename="../core/profilereader.cpp" line="141" />
        <source>%1: missing</source>
        <translation>%1 : introuvable</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="63" />
        <source>%1: expected text, found %2</source>
        <translation>%1 : texte attendu, trouvé : %2</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="75" />
        <location filename="../core/profilereader.cpp" line="82" />
        <source>%1: expected a whole number, found %2</source>
        <translation>%1 : nombre entier attendu, trouvé : %2</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="95" />
        <source>%1: expected a number, found %2</source>
        <translation>%1 : nombre attendu, trouvé : %2</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="102" />
        <source>%1: %2 is no angle</source>
        <translation>%1 : %2 n'est pas un angle</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="109" />
        <source>%1: %2 has more decimals than the format allows (%3)</source>
        <translation>%1 : %2 a plus de décimales que le format ne le permet (%3)</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="113" />
        <source>whole degrees</source>
        <translation>degrés entiers</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="114" />
        <source>one decimal</source>
        <translation>une décimale</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="124" />
        <source>poses: %1</source>
        <translation>poses : %1</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="126" />
        <location filename="../core/profilereader.cpp" line="174" />
        <location filename="../core/profilereader.cpp" line="234" />
        <source>missing</source>
        <translation>introuvable</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="127" />
        <location filename="../core/profilereader.cpp" line="235" />
        <source>expected an object, found %1</source>
        <translation>objet attendu, trouvé : %1</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="147" />
        <source>%1: expected a list of %2 angles, found %3</source>
        <translation>%1 : liste de %2 angles attendue, trouvé : %3</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="151" />
        <source>%1 values</source>
        <translation>%1 valeurs</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="159" />
        <source>%1: joint %2</source>
        <translation>%1 : articulation %2</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="171" />
        <source>foods: %1</source>
        <translation>foods (aliments) : %1</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="176" />
        <source>expected %1 names, found %2</source>
        <translation>%1 noms attendus, %2 trouvés</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="180" />
        <source>expected a list of names, found %1</source>
        <translation>liste de noms attendue, trouvé : %1</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="187" />
        <source>food %1: expected text, found %2</source>
        <translation>aliment %1 : texte attendu, trouvé : %2</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="211" />
        <source>setting %1: missing</source>
        <translation>réglage %1 : introuvable</translation>
    </message>
    <message>
        <location filename="../core/profilereader.cpp" line="232" />
        <source>settings: %1</source>
        <translation>settings (réglages) : %1</translation>
    </message>
</context>
<context>
    <name>spoonful::ProfileStore</name>
    <message>
        <location filename="../core/profilestore.cpp" line="111" />
        <source>not a regular file</source>
        <translation>n'est pas un fichier ordinaire</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="115" />
        <source>%1 bytes, too large to be a profile (at most %2)</source>
        <translation>%1 octets, trop gros pour être un profil (au plus %2)</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="121" />
        <source>cannot be read: %1</source>
        <translation>ne peut pas être lu : %1</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="136" />
        <source>%1 is not a directory</source>
        <translation>%1 n'est pas un dossier</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="147" />
        <source>not a profile file name (a-z, 0-9 and - before .json)</source>
        <translation>ce n'est pas un nom de fichier de profil (a-z, 0-9 et - avant .json)</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="171" />
        <location filename="../core/profilestore.cpp" line="268" />
        <source>"%1" is not a profile id</source>
        <translation>« %1 » n'est pas un identifiant de profil</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="178" />
        <source>%1: no such profile in %2</source>
        <translation>%1 : ce profil n'existe pas dans %2</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="195" />
        <source>not saved: %1</source>
        <translation>non enregistré : %1</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="199" />
        <source>not saved: "%1" is not a profile id</source>
        <translation>non enregistré : « %1 » n'est pas un identifiant de profil</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="210" />
        <source>not saved: cannot create the directory %1</source>
        <translation>non enregistré : impossible de créer le dossier %1</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="216" />
        <source>not saved: %1 %2; it is left as it is</source>
        <translation>non enregistré : %1 %2 ; il est laissé tel quel</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="220" />
        <source>not saved: %1 is damaged (%2) and is left untouched; repair or remove it by hand, or save under another name</source>
        <translation>non enregistré : %1 est endommagé (%2) et n'a pas été modifié ; réparez-le ou supprimez-le à la main, ou enregistrez sous un autre nom</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="232" />
        <source>not saved: cannot write in %1: %2</source>
        <translation>non enregistré : impossible d'écrire dans %1 : %2</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="237" />
        <location filename="../core/profilestore.cpp" line="254" />
        <source>not saved: writing %1 failed: %2; the previous version is unchanged</source>
        <translation>non enregistré : l'écriture de %1 a échoué : %2 ; la version précédente est inchangée</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="247" />
        <source>not saved: cannot keep the previous version of %1: %2</source>
        <translation>non enregistré : impossible de conserver la version précédente de %1 : %2</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="259" />
        <source>saved, but the previous version could not become %1.bak (%2); it is in %1.bak.new</source>
        <translation>enregistré, mais la version précédente n'a pas pu devenir %1.bak (%2) ; elle se trouve dans %1.bak.new</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="273" />
        <source>%1: no such profile</source>
        <translation>%1 : ce profil n'existe pas</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="275" />
        <source>%1 is damaged (%2) and is left untouched; repair or remove it by hand</source>
        <translation>%1 est endommagé (%2) et n'a pas été modifié ; réparez-le ou supprimez-le à la main</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="279" />
        <source>cannot remove %1: %2</source>
        <translation>impossible de supprimer %1 : %2</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="289" />
        <source>not imported: %1: no such file</source>
        <translation>non importé : %1 : ce fichier n'existe pas</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="291" />
        <location filename="../core/profilestore.cpp" line="293" />
        <source>not imported: %1: %2</source>
        <translation>non importé : %1 : %2</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="300" />
        <source>not imported: %1 appeared meanwhile</source>
        <translation>non importé : %1 est apparu entre-temps</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="310" />
        <source>not exported: %1</source>
        <translation>non exporté : %1</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="314" />
        <source>not exported: cannot write %1: %2</source>
        <translation>non exporté : impossible d'écrire %1 : %2</translation>
    </message>
    <message>
        <location filename="../core/profilestore.cpp" line="318" />
        <location filename="../core/profilestore.cpp" line="321" />
        <source>not exported: writing %1 failed: %2</source>
        <translation>non exporté : l'écriture de %1 a échoué : %2</translation>
    </message>
</context>
<context>
    <name>spoonful::ProfileUpload</name>
    <message>
        <location filename="../core/profileupload.cpp" line="24" />
        <source>setting %1</source>
        <translation>réglage %1</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="26" />
        <source>food %1 (a stand-in name while bowls trade names)</source>
        <translation>aliment %1 (nom provisoire pendant que les bols échangent leurs noms)</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="28" />
        <source>food %1</source>
        <translation>aliment %1</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="29" />
        <source>pose %1</source>
        <translation>pose %1</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="59" />
        <source>the profile is not valid: %1</source>
        <translation>le profil n'est pas valide : %1</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="63" />
        <source>Food %1: %2</source>
        <translation>Aliment %1 : %2</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="81" />
        <source>the cycle of bowl %1 fails: %2</source>
        <translation>le cycle du bol %1 échoue : %2</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="121" />
        <source>the connection is gone</source>
        <translation>la connexion est perdue</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="125" />
        <source>not uploaded: %1</source>
        <translation>non envoyé : %1</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="136" />
        <source>%1 change(s) sent and saved on the robot</source>
        <translation>%1 modification(s) envoyée(s) et enregistrée(s) sur le robot</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="138" />
        <source>the robot did not save: %1</source>
        <translation>le robot n'a pas enregistré : %1</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="143" />
        <source>%1 change(s) sent, not saved on the robot</source>
        <translation>%1 modification(s) envoyée(s), non enregistrée(s) sur le robot</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="167" />
        <source>%1: %2 (the robot keeps the arm and every pose above its table plane)</source>
        <translation>%1 : %2 (le robot garde le bras et chaque pose au-dessus de son plan de table)</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="171" />
        <source>upload stopped at %1: %2 (%3)</source>
        <translation>envoi arrêté à %1 : %2 (%3)</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="195" />
        <source>%1; nothing was changed</source>
        <translation>%1 ; rien n'a été modifié</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="197" />
        <source>%1; what was sent before it is in the robot's working memory, not saved</source>
        <translation>%1 ; ce qui a été envoyé avant se trouve dans la mémoire de travail du robot, sans être enregistré</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="208" />
        <source>%1; the %2 change(s) already made were put back</source>
        <translation>%1 ; les %2 modification(s) déjà effectuée(s) ont été annulée(s)</translation>
    </message>
    <message>
        <location filename="../core/profileupload.cpp" line="209" />
        <location filename="../core/profileupload.cpp" line="222" />
        <source>%1; only %2 of the %3 change(s) already made could be put back</source>
        <translation>%1 ; seules %2 des %3 modification(s) déjà effectuée(s) ont pu être annulées</translation>
    </message>
</context>
<context>
    <name>spoonful::QtBluetoothBackend</name>
    <message>
        <location filename="../core/bluetoothbackend.cpp" line="94" />
        <source>the Bluetooth adapter cannot look up that device's services</source>
        <translation>l'adaptateur Bluetooth ne peut pas interroger les services de cet appareil</translation>
    </message>
</context>
<context>
    <name>spoonful::RobotClient</name>
    <message>
        <location filename="../core/robotclient.cpp" line="16" />
        <source>the robot went away before it answered</source>
        <translation>le robot s'est déconnecté avant de répondre</translation>
    </message>
    <message>
        <location filename="../core/robotclient.cpp" line="18" />
        <source>the robot did not answer in time</source>
        <translation>le robot n'a pas répondu à temps</translation>
    </message>
    <message>
        <location filename="../core/robotclient.cpp" line="19" />
        <source>error %1: %2</source>
        <translation>erreur %1 : %2</translation>
    </message>
    <message>
        <location filename="../core/robotsync.cpp" line="38" />
        <source>no handshake: %1</source>
        <translation>échec de la négociation : %1</translation>
    </message>
    <message>
        <location filename="../core/robotsync.cpp" line="45" />
        <source>This robot runs firmware %1 speaking protocol %2; this console speaks protocol %3. Update the robot's firmware (or the console) so that both match.</source>
        <translation>Ce robot utilise le firmware %1, qui parle le protocole %2 ; cette console parle le protocole %3. Mettez à jour le firmware du robot (ou la console) pour qu'ils correspondent.</translation>
    </message>
    <message>
        <location filename="../core/robotsync.cpp" line="48" />
        <source>(unknown)</source>
        <translation>(inconnu)</translation>
    </message>
    <message>
        <location filename="../core/robotsync.cpp" line="63" />
        <source>could not read the robot's settings: %1</source>
        <translation>impossible de lire les réglages du robot : %1</translation>
    </message>
    <message>
        <location filename="../core/robotclient.cpp" line="116" />
        <source>the robot stopped sending status for %1 ms</source>
        <translation>le robot a cessé d'envoyer son état pendant %1 ms</translation>
    </message>
</context>
<context>
    <name>spoonful::RobotWords</name>
    <message>
        <location filename="../core/robotwords.cpp" line="27" />
        <source>Swipe right</source>
        <translation>Balayage vers la droite</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="29" />
        <source>Swipe left</source>
        <translation>Balayage vers la gauche</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="31" />
        <source>Swipe up</source>
        <translation>Balayage vers le haut</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="32" />
        <source>A hand held still in front of the sensor (hover)</source>
        <translation>Une main immobile devant le capteur</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="36" />
        <source>Switch %1 held: the arm stops</source>
        <translation>Contacteur %1 maintenu : le bras s'arrête</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="37" />
        <source>Switch %1 pressed</source>
        <translation>Contacteur %1 appuyé</translation>
    </message>
    <message numerus="yes">
        <location filename="../core/robotwords.cpp" line="39" />
        <source>A bounce on switch %1 was filtered (%n contact changes)</source>
        <translation>
            <numerusform>Un rebond du contacteur %1 a été filtré (%n changement de contact)</numerusform>
            <numerusform>Un rebond du contacteur %1 a été filtré (%n changements de contact)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="43" />
        <source>Bowl %1 offered: %2</source>
        <translation>Bol %1 proposé : %2</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="46" />
        <source>Bowl %1 selected: %2</source>
        <translation>Bol %1 choisi : %2</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="49" />
        <source>Serving bowl %1: %2</source>
        <translation>Service du bol %1 : %2</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="52" />
        <source>The scan stopped offering bowls: a press starts it again</source>
        <translation>Le défilement ne propose plus de bols : un appui le relance</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="56" />
        <source>Gesture ignored: the spoon is at the mouth or on its way there</source>
        <translation>Geste ignoré : la cuillère est à la bouche ou en route vers elle</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="58" />
        <source>Ignored: the arm is busy (a long press still stops it)</source>
        <translation>Ignoré : le bras est occupé (un appui long l'arrête toujours)</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="60" />
        <source>Bowl %1 was not served: %2</source>
        <translation>Le bol %1 n'a pas été servi : %2</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="74" />
        <source>No error</source>
        <translation>Aucune erreur</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="76" />
        <source>The robot does not know that command or setting</source>
        <translation>Le robot ne connaît pas cette commande ou ce réglage</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="78" />
        <source>The command was not written as the robot expects</source>
        <translation>La commande n’est pas écrite comme le robot l’attend</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="80" />
        <source>A value is outside what the robot allows (joint limits included)</source>
        <translation>Une valeur sort de ce que le robot permet (limites des articulations comprises)</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="83" />
        <source>The line was too long for the robot</source>
        <translation>La ligne était trop longue pour le robot</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="85" />
        <source>The line held a character the robot does not take</source>
        <translation>La ligne contenait un caractère que le robot n’accepte pas</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="88" />
        <source>The robot understood no food and no command</source>
        <translation>Le robot n’a compris aucun aliment ni aucun ordre</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="90" />
        <source>The words name two foods equally well: the robot moves nothing</source>
        <translation>Les mots désignent deux aliments aussi bien l’un que l’autre : le robot ne bouge pas</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="93" />
        <source>The arm is busy with a cycle or a move: stop it first</source>
        <translation>Le bras est occupé par un cycle ou un mouvement : arrêtez-le d’abord</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="96" />
        <source>The face sensor is not working: the arm does not go to the mouth</source>
        <translation>Le capteur du visage ne fonctionne pas : le bras ne va pas à la bouche</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="99" />
        <source>The robot is still starting up</source>
        <translation>Le robot est encore en train de démarrer</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="101" />
        <source>The spoon would go below the table</source>
        <translation>La cuillère passerait sous la table</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="103" />
        <source>The robot's memory did not keep what was written</source>
        <translation>La mémoire du robot n’a pas gardé ce qui a été écrit</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="106" />
        <source>There is nothing to resume</source>
        <translation>Il n’y a rien à reprendre</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="108" />
        <source>Part of the line was lost on the way: the robot ignored it</source>
        <translation>Une partie de la ligne s’est perdue en route : le robot l’a ignorée</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="111" />
        <source>The person is at the spoon: the arm waits until they have drawn back</source>
        <translation>La personne est à la cuillère : le bras attend qu’elle se soit retirée</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="114" />
        <source>That name cannot be a food: it must hold a letter, be no command word such as "stop" or "resume", and differ from the other bowls' names</source>
        <translation>Ce nom ne peut pas être un aliment : il doit contenir une lettre, ne pas être un ordre comme « stop » ou « resume » et différer des noms des autres bols</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="118" />
        <source>Locked: enter the caregiver code</source>
        <translation>Verrouillé : saisissez le code aidant</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="120" />
        <source>That is not the caregiver code; each wrong code makes the next try wait longer</source>
        <translation>Ce n’est pas le code aidant ; chaque code erroné allonge l’attente avant l’essai suivant</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="123" />
        <source>Too soon after a wrong code: wait a little, then try again</source>
        <translation>Trop tôt après un code erroné : patientez un peu, puis réessayez</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="126" />
        <source>The robot answered error %1, which this console does not know</source>
        <translation>Le robot a répondu par l’erreur %1, que cette console ne connaît pas</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="136" />
        <source>The robot went away before it answered</source>
        <translation>Le robot s’est déconnecté avant de répondre</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="138" />
        <source>The robot did not answer in time</source>
        <translation>Le robot n’a pas répondu à temps</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="152" />
        <source>The arm stopped short of the mouth: the face is closer than the taught mouth</source>
        <translation>Le bras s’est arrêté avant la bouche : le visage est plus près que la bouche apprise</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="154" />
        <source>The arm stopped</source>
        <translation>Le bras s’est arrêté</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="156" />
        <source>The arm carries on</source>
        <translation>Le bras continue</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="158" />
        <source>The robot was reset: it holds where it is</source>
        <translation>Le robot a été réinitialisé : il reste où il est</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="160" />
        <source>The arm stopped: the spoon would have gone below the table</source>
        <translation>Le bras s’est arrêté : la cuillère serait passée sous la table</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="162" />
        <source>Jogging stopped: the jog commands stopped coming</source>
        <translation>Le déplacement manuel s’est arrêté : les ordres ont cessé d’arriver</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="165" />
        <source>The robot restarted after a fault: the arm holds where it was</source>
        <translation>Le robot a redémarré après une panne : le bras reste où il était</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="167" />
        <source>The robot restarted: the arm holds where it was</source>
        <translation>Le robot a redémarré : le bras reste où il était</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="168" />
        <source>The robot was switched on</source>
        <translation>Le robot a été allumé</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="171" />
        <source>Bowl %1: the face is closer than the taught mouth, so the spoon stopped there</source>
        <translation>Bol %1 : le visage est plus près que la bouche apprise, la cuillère s’est donc arrêtée là</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="173" />
        <source>Bowl %1: the spoonful was abandoned</source>
        <translation>Bol %1 : la cuillerée a été abandonnée</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="175" />
        <source>Bowl %1: nobody came to the spoon in time; the arm goes back</source>
        <translation>Bol %1 : personne n’est venu à la cuillère à temps ; le bras revient</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="187" />
        <source>Switch %1</source>
        <translation>Contacteur %1</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="189" />
        <source>Gesture sensor</source>
        <translation>Capteur de gestes</translation>
    </message>
    <message>
        <location filename="../core/robotwords.cpp" line="191" />
        <source>Scan</source>
        <translation>Défilement</translation>
    </message>
</context>
<context>
    <name>spoonful::SafeFile</name>
    <message>
        <location filename="../core/safefile.cpp" line="21" />
        <source>system error</source>
        <translation>erreur système</translation>
    </message>
</context>
<context>
    <name>spoonful::SerialLink</name>
    <message>
        <location filename="../core/seriallink.cpp" line="43" />
        <source>No serial port given: type the port's name, e.g. /dev/ttyACM0, /dev/ttyUSB0 or /dev/rfcomm0.</source>
        <translation>Aucun port série indiqué : saisissez le nom du port, par ex. /dev/ttyACM0, /dev/ttyUSB0 ou /dev/rfcomm0.</translation>
    </message>
    <message>
        <location filename="../core/seriallink.cpp" line="122" />
        <source>The connection on %1 was lost (%2): was the cable unplugged, the robot switched off, or the Bluetooth link dropped?</source>
        <translation>La connexion sur %1 a été perdue (%2) : le câble a-t-il été débranché, le robot éteint, ou la liaison Bluetooth coupée ?</translation>
    </message>
    <message>
        <location filename="../core/seriallink.cpp" line="144" />
        <source>%1 is busy: another program has the port (a serial monitor? ModemManager?). Close it and try again.</source>
        <translation>%1 est occupé : un autre programme utilise le port (un moniteur série ? ModemManager ?). Fermez-le et réessayez.</translation>
    </message>
    <message>
        <location filename="../core/seriallink.cpp" line="149" />
        <source>There is no serial port %1: is the robot plugged in and switched on? (For Bluetooth through /dev/rfcomm0, bind it first: see docs/links.md.)</source>
        <translation>Le port série %1 n'existe pas : le robot est-il branché et allumé ? (Pour le Bluetooth via /dev/rfcomm0, liez-le d'abord : voir docs/links.md.)</translation>
    </message>
    <message>
        <location filename="../core/seriallink.cpp" line="157" />
        <source>You may not open %1: add yourself to the dialout group: sudo usermod -aG dialout $USER, then log in again.</source>
        <translation>Vous n'avez pas le droit d'ouvrir %1 : ajoutez-vous au groupe dialout : sudo usermod -aG dialout $USER, puis reconnectez-vous.</translation>
    </message>
    <message>
        <location filename="../core/seriallink.cpp" line="164" />
        <source>%1 is not a serial port (%2).</source>
        <translation>%1 n'est pas un port série (%2).</translation>
    </message>
    <message>
        <location filename="../core/seriallink.cpp" line="165" />
        <source>%1 refused the line settings (baud rate, 8N1, no flow control): %2.</source>
        <translation>%1 a refusé les réglages de la ligne (débit, 8N1, sans contrôle de flux) : %2.</translation>
    </message>
    <message>
        <location filename="../core/seriallink.cpp" line="170" />
        <source>Could not open %1: %2.</source>
        <translation>Impossible d'ouvrir %1 : %2.</translation>
    </message>
</context>
<context>
    <name>spoonful::SimLink</name>
    <message>
        <location filename="../core/simlink.cpp" line="85" />
        <source>simulated robot</source>
        <translation>robot simulé</translation>
    </message>
</context>
<context>
    <name>spoonful::SpeechConfirmation</name>
    <message>
        <location filename="../core/speechconfirmation.cpp" line="17" />
        <source>No speech engine is installed, so confirmations are not spoken (install qt6-speech-speechd-plugin and speech-dispatcher-espeak-ng).</source>
        <translation>Aucun moteur de synthèse vocale n'est installé, les confirmations ne sont donc pas énoncées (installez qt6-speech-speechd-plugin et speech-dispatcher-espeak-ng).</translation>
    </message>
    <message>
        <location filename="../core/speechconfirmation.cpp" line="23" />
        <source>The speech engine did not start, so confirmations are not spoken.</source>
        <translation>Le moteur de synthèse vocale n'a pas démarré, les confirmations ne sont donc pas énoncées.</translation>
    </message>
    <message>
        <location filename="../core/speechconfirmation.cpp" line="28" />
        <source>This console was built without Qt TextToSpeech, so confirmations are not spoken.</source>
        <translation>Cette console a été compilée sans Qt TextToSpeech, les confirmations ne sont donc pas énoncées.</translation>
    </message>
    <message>
        <location filename="../core/speechconfirmation.cpp" line="39" />
        <source>Serving %1</source>
        <translation>Service : %1</translation>
    </message>
    <message>
        <location filename="../core/speechconfirmation.cpp" line="44" />
        <source>Bowl %1, %2</source>
        <extracomment>a switch, a swipe or the scan chose a bowl: its number, then its food ("Bowl 2, soup")</extracomment>
        <translation>Bol %1, %2</translation>
    </message>
    <message>
        <location filename="../core/speechconfirmation.cpp" line="49" />
        <source>Not served</source>
        <extracomment>a serve by switch, scan or hover was refused; the screen says why</extracomment>
        <translation>Non servi</translation>
    </message>
    <message>
        <location filename="../core/speechconfirmation.cpp" line="51" />
        <source>Stopped</source>
        <translation>Arrêt</translation>
    </message>
    <message>
        <location filename="../core/speechconfirmation.cpp" line="53" />
        <source>Carrying on</source>
        <translation>Reprise</translation>
    </message>
</context>
<context>
    <name>spoonful::SpeechListener</name>
    <message>
        <location filename="../core/speechlistener.cpp" line="73" />
        <source>The recogniser cannot hear %1: no pronunciation is known. Rename the food, or add a line such as "%2  S UW P" to %3 (docs/speech.md).</source>
        <translation>La reconnaissance vocale ne peut pas entendre %1 : aucune prononciation n'est connue. Renommez l'aliment, ou ajoutez une ligne telle que « %2  S UW P » à %3 (docs/speech.md).</translation>
    </message>
    <message>
        <location filename="../core/speechlistener.cpp" line="128" />
        <source>Connect a robot first: the recogniser listens for its food names.</source>
        <translation>Connectez d'abord un robot : la reconnaissance vocale écoute ses noms d'aliments.</translation>
    </message>
</context>
<context>
    <name>spoonful::SpeechRecognizer</name>
    <message>
        <location filename="../core/speechrecognizer.cpp" line="37" />
        <source>Cannot write the speech grammar: %1</source>
        <translation>Impossible d'écrire la grammaire vocale : %1</translation>
    </message>
    <message>
        <location filename="../core/speechrecognizer.cpp" line="99" />
        <source>The speech recogniser did not start with the grammar (model in %1)</source>
        <translation>La reconnaissance vocale n'a pas démarré avec la grammaire (modèle dans %1)</translation>
    </message>
    <message>
        <location filename="../core/speechrecognizer.cpp" line="328" />
        <source>The US English speech model is not installed (%1): install pocketsphinx-en-us.</source>
        <translation>Le modèle vocal anglais américain n'est pas installé (%1) : installez pocketsphinx-en-us.</translation>
    </message>
    <message>
        <location filename="../core/speechrecognizer.cpp" line="347" />
        <source>The pronouncing dictionary cannot be read: %1</source>
        <translation>Impossible de lire le dictionnaire de prononciation : %1</translation>
    </message>
    <message>
        <location filename="../core/speechrecognizer.cpp" line="362" />
        <source>This console was built without speech recognition: install libpocketsphinx-dev and pocketsphinx-en-us and build it again.</source>
        <translation>Cette console a été compilée sans reconnaissance vocale : installez libpocketsphinx-dev et pocketsphinx-en-us, puis recompilez-la.</translation>
    </message>
</context>
<context>
    <name>spoonful::TaughtCycle</name>
    <message>
        <location filename="../core/taughtcycle.cpp" line="53" />
        <source>%1 (new)</source>
        <translation>%1 (nouvelle)</translation>
    </message>
    <message>
        <location filename="../core/taughtcycle.cpp" line="86" />
        <source>there is no such pose slot</source>
        <translation>cet emplacement de pose n'existe pas</translation>
    </message>
    <message>
        <location filename="../core/taughtcycle.cpp" line="92" />
        <source>bowl %1: %2</source>
        <translation>bol %1 : %2</translation>
    </message>
</context>
<context>
    <name>spoonful::WavFileInput</name>
    <message>
        <location filename="../core/speechaudio.cpp" line="170" />
        <source>Cannot read %1: %2</source>
        <translation>Impossible de lire %1 : %2</translation>
    </message>
    <message>
        <location filename="../core/speechaudio.cpp" line="193" />
        <source>%1 is not a 16-bit PCM WAV file.</source>
        <translation>%1 n'est pas un fichier WAV PCM 16 bits.</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::ArmView</name>
    <message>
        <location filename="../app/armview.cpp" line="25" />
        <source>Arm drawing</source>
        <translation>Dessin du bras</translation>
    </message>
    <message>
        <location filename="../app/armview.cpp" line="26" />
        <source>The arm seen from the side and from above, with the spoon and the taught poses</source>
        <translation>Le bras vu de côté et de dessus, avec la cuillère et les poses mémorisées</translation>
    </message>
    <message>
        <location filename="../app/armview.cpp" line="28" />
        <source>Side view: the arm's own plane (reach against height). Top view: seen from above. Faint dots are the taught poses.</source>
        <translation>Vue de côté : le plan propre du bras (portée en fonction de la hauteur). Vue de dessus : vu d'en haut. Les points pâles sont les poses mémorisées.</translation>
    </message>
    <message>
        <location filename="../app/armview.cpp" line="104" />
        <source>rest</source>
        <translation>repos</translation>
    </message>
    <message>
        <location filename="../app/armview.cpp" line="106" />
        <source>mouth</source>
        <translation>bouche</translation>
    </message>
    <message>
        <location filename="../app/armview.cpp" line="109" />
        <source>bowl %1 approach</source>
        <translation>bol %1 : approche</translation>
    </message>
    <message>
        <location filename="../app/armview.cpp" line="110" />
        <source>bowl %1 dip</source>
        <translation>bol %1 : plongée</translation>
    </message>
    <message>
        <location filename="../app/armview.cpp" line="111" />
        <source>bowl %1 scoop</source>
        <translation>bol %1 : ramassage</translation>
    </message>
    <message>
        <location filename="../app/armview.cpp" line="112" />
        <source>bowl %1 lift</source>
        <translation>bol %1 : remontée</translation>
    </message>
    <message>
        <location filename="../app/armdrawing.cpp" line="62" />
        <source>Side view</source>
        <translation>Vue de côté</translation>
    </message>
    <message>
        <location filename="../app/armdrawing.cpp" line="106" />
        <source>table</source>
        <translation>table</translation>
    </message>
    <message>
        <location filename="../app/armdrawing.cpp" line="129" />
        <source>dip</source>
        <translation>plongée</translation>
    </message>
    <message>
        <location filename="../app/armdrawing.cpp" line="130" />
        <source>lift</source>
        <translation>remontée</translation>
    </message>
    <message>
        <location filename="../app/armdrawing.cpp" line="154" />
        <source>Waiting for the arm's position</source>
        <translation>En attente de la position du bras</translation>
    </message>
    <message>
        <location filename="../app/armdrawing.cpp" line="188" />
        <source>5 in</source>
        <translation>5 po</translation>
    </message>
    <message>
        <location filename="../app/armdrawing.cpp" line="188" />
        <source>100 mm</source>
        <translation>100 mm</translation>
    </message>
    <message>
        <location filename="../app/armdrawing.cpp" line="204" />
        <source>Top view</source>
        <translation>Vue de dessus</translation>
    </message>
    <message>
        <location filename="../app/armdrawing.cpp" line="245" />
        <source>bowl %1</source>
        <translation>bol %1</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::BluetoothScan</name>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="25" />
        <source>The search took too long and was stopped. Switch the robot on, make sure no phone is connected to it, and search again.</source>
        <translation>La recherche prenait trop de temps et a été arrêtée. Allumez le robot, vérifiez qu'aucun téléphone n'y est connecté et relancez la recherche.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="74" />
        <source>%1 is not paired.</source>
        <translation>%1 n'est pas appairé.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="76" />
        <source>Paired with %1. Now press Connect.</source>
        <translation>Appairé avec %1. Appuyez maintenant sur Connecter.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="82" />
        <source>Pairing failed. Check that the robot is on and near, that its PIN is 1234 (the HC-06's default), or pair it in the system's Bluetooth settings instead.</source>
        <translation>L'appairage a échoué. Vérifiez que le robot est allumé et proche, que son code PIN est 1234 (celui du HC-06 par défaut), ou appairez-le depuis les réglages Bluetooth du système.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="88" />
        <source>Bluetooth reported an error. Check that Bluetooth is switched on, then try again.</source>
        <translation>Le Bluetooth a signalé une erreur. Vérifiez qu'il est activé, puis réessayez.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="95" />
        <source>This computer has no Bluetooth adapter, or it is switched off. Plug in an adapter or switch Bluetooth on; a USB cable to the robot (Serial port) or the simulated robot work without one.</source>
        <translation>Cet ordinateur n'a pas d'adaptateur Bluetooth, ou il est éteint. Branchez un adaptateur ou activez le Bluetooth ; un câble USB vers le robot (Port série) ou le robot simulé fonctionnent sans.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="106" />
        <source>Bluetooth is switched off on this computer. Switch it on (in the system settings, or: bluetoothctl power on), then search again.</source>
        <translation>Le Bluetooth est désactivé sur cet ordinateur. Activez-le (dans les réglages du système, ou : bluetoothctl power on), puis relancez la recherche.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="136" />
        <source>Bluetooth is switched off on this computer. Switch it on, then search again.</source>
        <translation>Le Bluetooth est désactivé sur cet ordinateur. Activez-le, puis relancez la recherche.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="140" />
        <source>This computer has no Bluetooth adapter, or it is switched off. Plug in an adapter or switch Bluetooth on.</source>
        <translation>Cet ordinateur n'a pas d'adaptateur Bluetooth, ou il est éteint. Branchez un adaptateur ou activez le Bluetooth.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="145" />
        <source>The Bluetooth search failed (%1). Try again; if it keeps failing, pair the robot in the system's Bluetooth settings.</source>
        <translation>La recherche Bluetooth a échoué (%1). Réessayez ; si elle échoue encore, appairez le robot depuis les réglages Bluetooth du système.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="159" />
        <source>Searching for Bluetooth devices (about 15 s). Switch the robot on; its module is usually called HC-06.</source>
        <translation>Recherche d'appareils Bluetooth (environ 15 s). Allumez le robot ; son module s'appelle en général HC-06.</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/bluetoothscan.cpp" line="214" />
        <source>%n other device(s) (phones, headsets...) offer no serial port and are not listed.</source>
        <translation>
            <numerusform>%n autre appareil (téléphones, casques...) ne propose pas de port série et n'est pas listé.</numerusform>
            <numerusform>%n autres appareils (téléphones, casques...) ne proposent pas de port série et ne sont pas listés.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="217" />
        <source>No Bluetooth device answered. Switch the robot on, keep it within a few metres, make sure no phone is connected to it, and search again.</source>
        <translation>Aucun appareil Bluetooth n'a répondu. Allumez le robot, gardez-le à quelques mètres, vérifiez qu'aucun téléphone n'y est connecté et relancez la recherche.</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/bluetoothscan.cpp" line="219" />
        <source>Search finished: %n device(s) found. Choose the robot, pair it if it is not paired yet, then connect.</source>
        <translation>
            <numerusform>Recherche terminée : %n appareil trouvé. Choisissez le robot, appairez-le s'il ne l'est pas encore, puis connectez-vous.</numerusform>
            <numerusform>Recherche terminée : %n appareils trouvés. Choisissez le robot, appairez-le s'il ne l'est pas encore, puis connectez-vous.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="238" />
        <source>Choose a device to pair first.</source>
        <translation>Choisissez d'abord l'appareil à appairer.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="253" />
        <source>Now press Connect.</source>
        <translation>Appuyez maintenant sur Connecter.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="262" />
        <source>A PIN is 1 to 16 letters or digits, without spaces (the HC-06's is 1234 unless it was changed).</source>
        <translation>Un code PIN compte de 1 à 16 lettres ou chiffres, sans espace (celui du HC-06 est 1234, sauf s'il a été changé).</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="268" />
        <source>A pairing is already under way: wait for it to finish.</source>
        <translation>Un appairage est déjà en cours : attendez qu'il se termine.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothscan.cpp" line="275" />
        <source>Pairing with %1 (PIN %2)...</source>
        <translation>Appairage avec %1 (code PIN %2)...</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::ConnectPanel</name>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="80" />
        <source>Type or choose the robot's Bluetooth address first (six pairs of hex digits, e.g. 98:D3:31:FB:2C:11).</source>
        <translation>Saisissez ou choisissez d'abord l'adresse Bluetooth du robot (six paires de chiffres hexadécimaux, par ex. 98:D3:31:FB:2C:11).</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="123" />
        <source>Connection</source>
        <translation>Connexion</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="124" />
        <source>&amp;Disconnect</source>
        <translation>&amp;Déconnecter</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="125" />
        <source>Disconnect from the robot</source>
        <translation>Se déconnecter du robot</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="126" />
        <source>Close the connection; the console stops trying to reconnect</source>
        <translation>Ferme la connexion ; la console cesse d'essayer de se reconnecter</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="128" />
        <source>Connection problem</source>
        <translation>Problème de connexion</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="129" />
        <source>Connection state</source>
        <translation>État de la connexion</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="130" />
        <source>Connection details</source>
        <translation>Détails de la connexion</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="131" />
        <source>&amp;Go to the module's set-up</source>
        <translation>&amp;Aller à la configuration du module</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="132" />
        <source>Go to the HC-06 set-up</source>
        <translation>Aller à la configuration du HC-06</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="133" />
        <source>Factory PIN warning</source>
        <translation>Avertissement : code PIN d'usine</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="134" />
        <source>At start-up, connect &amp;to:</source>
        <translation>Au démarrage, se connec&amp;ter à :</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="142" />
        <source>the simulated robot</source>
        <translation>le robot simulé</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="143" />
        <source>the last robot used</source>
        <translation>le dernier robot utilisé</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="144" />
        <source>nothing</source>
        <translation>rien</translation>
    </message>
    <message>
        <location filename="../app/connectionstatusbox.cpp" line="146" />
        <source>What to connect to at start-up</source>
        <translation>À quoi se connecter au démarrage</translation>
    </message>
    <message>
        <location filename="../app/simulatedrobotbox.cpp" line="32" />
        <source>Simulated robot</source>
        <translation>Robot simulé</translation>
    </message>
    <message>
        <location filename="../app/simulatedrobotbox.cpp" line="33" />
        <source>The robot's own firmware running on this computer, with a simulated arm, sensor and person: try everything without hardware.</source>
        <translation>Le firmware du robot lui-même, exécuté sur cet ordinateur, avec un bras, un capteur et une personne simulés : essayez tout sans matériel.</translation>
    </message>
    <message>
        <location filename="../app/simulatedrobotbox.cpp" line="35" />
        <source>Connect to the &amp;simulated robot</source>
        <translation>Se connecter au robot &amp;simulé</translation>
    </message>
    <message>
        <location filename="../app/simulatedrobotbox.cpp" line="36" />
        <source>Connect to the simulated robot</source>
        <translation>Se connecter au robot simulé</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="96" />
        <source>Serial port (USB cable, /dev/rfcomm0)</source>
        <translation>Port série (câble USB, /dev/rfcomm0)</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="97" />
        <source>Serial ports found</source>
        <translation>Ports série trouvés</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="99" />
        <source>Refresh the list of serial ports</source>
        <translation>Rafraîchir la liste des ports série</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="100" />
        <source>&amp;Port:</source>
        <translation>&amp;Port :</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="101" />
        <source>/dev/ttyACM0, /dev/rfcomm0, /dev/pts/3 ...</source>
        <translation>/dev/ttyACM0, /dev/rfcomm0, /dev/pts/3 ...</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="102" />
        <source>Serial port path</source>
        <translation>Chemin du port série</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="103" />
        <source>Any serial device, pseudo-terminals and /dev/rfcomm0 included; Enter connects</source>
        <translation>Tout périphérique série, pseudo-terminaux et /dev/rfcomm0 compris ; Entrée connecte</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="104" />
        <source>&amp;Baud rate:</source>
        <translation>Dé&amp;bit (bauds) :</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="105" />
        <source>Baud rate</source>
        <translation>Débit en bauds</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="107" />
        <source>Connect to the serial port</source>
        <translation>Se connecter au port série</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="108" />
        <source>Serial port status</source>
        <translation>État du port série</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="150" />
        <source>Bluetooth (HC-06)</source>
        <translation>Bluetooth (HC-06)</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="98" />
        <source>Re&amp;fresh list</source>
        <translation>Ra&amp;fraîchir la liste</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="106" />
        <source>Connect to this p&amp;ort</source>
        <translation>Se c&amp;onnecter à ce port</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="180" />
        <source>Stop sear&amp;ching</source>
        <translation>Arrêter la re&amp;cherche</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="180" />
        <source>Search for devi&amp;ces</source>
        <translation>Re&amp;chercher des appareils</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="181" />
        <source>Stop the Bluetooth search</source>
        <translation>Arrêter la recherche Bluetooth</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="182" />
        <source>Search for Bluetooth devices</source>
        <translation>Rechercher des appareils Bluetooth</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="152" />
        <source>Bluetooth devices found</source>
        <translation>Appareils Bluetooth trouvés</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="153" />
        <source>Addr&amp;ess:</source>
        <translation>Adr&amp;esse :</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="154" />
        <source>98:D3:31:FB:2C:11</source>
        <translation>98:D3:31:FB:2C:11</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="155" />
        <source>Bluetooth address</source>
        <translation>Adresse Bluetooth</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="156" />
        <source>P&amp;IN:</source>
        <translation>Co&amp;de PIN :</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="158" />
        <source>The module's PIN</source>
        <translation>Code PIN du module</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="159" />
        <source>The PIN the robot's module asks for when pairing: 1234 unless it was changed at set-up</source>
        <translation>Le code PIN que demande le module du robot lors de l'appairage : 1234, sauf s'il a été changé lors de l'installation</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="160" />
        <source>P&amp;air</source>
        <translation>Appa&amp;irer</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="161" />
        <source>Pair with the Bluetooth device</source>
        <translation>Appairer avec l'appareil Bluetooth</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="162" />
        <source>Co&amp;nnect</source>
        <translation>Co&amp;nnecter</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="163" />
        <source>Connect over Bluetooth</source>
        <translation>Se connecter par Bluetooth</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="164" />
        <source>Bluetooth status</source>
        <translation>État du Bluetooth</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="166" />
        <source>Pair the robot's module once (PIN 1234), then connect.</source>
        <translation>Appairez le module du robot une fois (code PIN 1234), puis connectez-vous.</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="130" />
        <source>Type the serial port's name first, e.g. /dev/ttyACM0, /dev/ttyUSB0 or /dev/rfcomm0.</source>
        <translation>Saisissez d'abord le nom du port série, par ex. /dev/ttyACM0, /dev/ttyUSB0 ou /dev/rfcomm0.</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="144" />
        <source>That is not a Bluetooth address: it has six pairs of hex digits, e.g. 98:D3:31:FB:2C:11.</source>
        <translation>Ce n'est pas une adresse Bluetooth : elle compte six paires de chiffres hexadécimaux, par ex. 98:D3:31:FB:2C:11.</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="188" />
        <source>This robot's Bluetooth module may still have its factory PIN 1234 (this console has not seen it changed): any phone nearby can pair with it and move the arm. Give it its own PIN in the HC-06 set-up.</source>
        <translation>Le module Bluetooth de ce robot a peut-être encore son code PIN d'usine 1234 (cette console ne l'a pas vu changer) : n'importe quel téléphone à proximité peut s'y appairer et bouger le bras. Donnez-lui son propre code PIN dans la configuration du HC-06.</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="280" />
        <source>Disconnected</source>
        <translation>Déconnecté</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="282" />
        <source>Connecting</source>
        <translation>Connexion en cours</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="284" />
        <source>Handshaking</source>
        <translation>Négociation</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="286" />
        <source>Syncing</source>
        <translation>Synchronisation</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="288" />
        <source>Ready</source>
        <translation>Prêt</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="290" />
        <source>Incompatible</source>
        <translation>Incompatible</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="302" />
        <source>Not connected. Choose a robot below.</source>
        <translation>Non connecté. Choisissez un robot ci-dessous.</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/connectpanel.cpp" line="306" />
        <source>Trying %1 again in %n s (attempt %2).</source>
        <translation>
            <numerusform>Nouvel essai de %1 dans %n s (tentative %2).</numerusform>
            <numerusform>Nouvel essai de %1 dans %n s (tentative %2).</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="309" />
        <source>%1 is closed.</source>
        <translation>%1 est fermé.</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="312" />
        <source>Opening %1 ...</source>
        <translation>Ouverture de %1 ...</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="314" />
        <source>Checking which firmware %1 runs ...</source>
        <translation>Vérification du firmware de %1 ...</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="316" />
        <source>Reading the settings and poses of %1 ...</source>
        <translation>Lecture des réglages et des poses de %1 ...</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="318" />
        <source>Connected to %1, firmware %2.</source>
        <translation>Connecté à %1, firmware %2.</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="320" />
        <source>The console sends nothing to %1: its firmware speaks another protocol.</source>
        <translation>La console n'envoie rien à %1 : son firmware parle un autre protocole.</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="329" />
        <location filename="../app/connectpanel.cpp" line="330" />
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="345" />
        <source>Nothing will be sent to this robot until its firmware matches.</source>
        <translation>Rien ne sera envoyé à ce robot tant que son firmware ne correspond pas.</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="347" />
        <source>The console keeps trying by itself. To use another robot, choose it below.</source>
        <translation>La console continue d'essayer d'elle-même. Pour utiliser un autre robot, choisissez-le ci-dessous.</translation>
    </message>
    <message>
        <location filename="../app/connectpanel.cpp" line="350" />
        <source>Choose a robot below to try again.</source>
        <translation>Choisissez un robot ci-dessous pour réessayer.</translation>
    </message>
    <message>
        <location filename="../app/serialportbox.cpp" line="153" />
        <source>No serial ports found. Plug in the robot's USB cable and refresh, or type a port below.</source>
        <translation>Aucun port série trouvé. Branchez le câble USB du robot et rafraîchissez, ou saisissez un port ci-dessous.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="123" />
        <source>Search stopped.</source>
        <translation>Recherche arrêtée.</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="194" />
        <location filename="../app/bluetoothbox.cpp" line="199" />
        <source>(no name)</source>
        <translation>(sans nom)</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="195" />
        <source>(your robot, paired before)</source>
        <translation>(votre robot, déjà appairé)</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="202" />
        <source>(paired)</source>
        <translation>(appairé)</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="204" />
        <source>- your robot</source>
        <translation>- votre robot</translation>
    </message>
    <message>
        <location filename="../app/bluetoothbox.cpp" line="206" />
        <source>- probably the robot</source>
        <translation>- sans doute le robot</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="90" />
        <source>A module name is 1 to 20 letters, digits or signs, without spaces or accents.</source>
        <translation>Le nom du module compte de 1 à 20 lettres, chiffres ou signes, sans espaces ni accents.</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="99" />
        <source>A PIN is 4 digits.</source>
        <translation>Le code PIN compte 4 chiffres.</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="129" />
        <source>Type the USB-serial adapter's port first, e.g. /dev/ttyUSB0.</source>
        <translation>Saisissez d'abord le port de l'adaptateur USB-série, par ex. /dev/ttyUSB0.</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="157" />
        <source>Talking to the module (it answers after a pause of about a second per command)...</source>
        <translation>Dialogue avec le module (il répond après une pause d'environ une seconde par commande)...</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="185" />
        <source>Set up the Bluetooth module (HC-06, over a USB-serial adapter)</source>
        <translation>Configurer le module Bluetooth (HC-06, par un adaptateur USB-série)</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="186" />
        <source>The module still has its factory PIN 1234: any phone nearby can pair with the robot and command the arm. Give it a PIN of its own here (docs/hc06.md has the wiring).</source>
        <translation>Le module a encore son code PIN d'usine 1234 : n'importe quel téléphone à proximité peut s'appairer au robot et commander le bras. Donnez-lui ici son propre code PIN (docs/hc06.md décrit le câblage).</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="189" />
        <source>Adap&amp;ter:</source>
        <translation>Adap&amp;tateur :</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="190" />
        <source>The USB-serial adapter's port</source>
        <translation>Le port de l'adaptateur USB-série</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="191" />
        <source>Find modu&amp;le</source>
        <translation>Trouver &amp;le module</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="192" />
        <source>Find the module's baud rate and commands</source>
        <translation>Trouver la vitesse et les commandes du module</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="193" />
        <source>Na&amp;me:</source>
        <translation>No&amp;m :</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="194" />
        <source>New module name</source>
        <translation>Nouveau nom du module</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="195" />
        <source>Rename</source>
        <translation>Renommer</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="196" />
        <source>Rename the module</source>
        <translation>Renommer le module</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="197" />
        <source>Ne&amp;w PIN:</source>
        <translation>Nou&amp;veau code PIN :</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="198" />
        <source>New module PIN</source>
        <translation>Nouveau code PIN du module</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="199" />
        <source>Set PIN</source>
        <translation>Changer le code PIN</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="200" />
        <source>Set the module's PIN</source>
        <translation>Changer le code PIN du module</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="201" />
        <source>Ba&amp;ud:</source>
        <translation>Ba&amp;uds :</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="202" />
        <source>The module's new baud rate</source>
        <translation>La nouvelle vitesse du module en bauds</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="203" />
        <source>Set baud</source>
        <translation>Changer la vitesse</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="204" />
        <source>Set the module's baud rate</source>
        <translation>Changer la vitesse du module</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="205" />
        <source>Module set-up status</source>
        <translation>État de la configuration du module</translation>
    </message>
    <message>
        <location filename="../app/modulesetupbox.cpp" line="207" />
        <source>Take the module off the robot's D0/D1 and wire it to a USB-serial adapter; nothing may be connected to it over Bluetooth (its light blinks).</source>
        <translation>Débranchez le module des broches D0/D1 du robot et reliez-le à un adaptateur USB-série ; rien ne doit y être connecté en Bluetooth (son voyant clignote).</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="125" />
        <source>First steps with a new robot (%1 of %2 done)</source>
        <translation>Premiers pas avec un robot neuf (%1 sur %2 faits)</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="141" />
        <source>done</source>
        <translation>fait</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="141" />
        <source>to do</source>
        <translation>à faire</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="148" />
        <source>Connect to the robot (below)</source>
        <translation>Se connecter au robot (ci-dessous)</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="149" />
        <source>Name the bowls' foods (Teach)</source>
        <translation>Nommer les aliments des bols (Apprentissage)</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="150" />
        <source>Teach the mouth pose (Teach)</source>
        <translation>Apprendre la pose de la bouche (Apprentissage)</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="151" />
        <source>Teach each bowl's poses (Teach)</source>
        <translation>Apprendre les poses de chaque bol (Apprentissage)</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="152" />
        <source>Try a whole cycle slowly (Teach)</source>
        <translation>Essayer lentement un cycle complet (Apprentissage)</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="153" />
        <source>Keep it on the robot (save to its memory)</source>
        <translation>Conserver sur le robot (enregistrer dans sa mémoire)</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="155" />
        <source>Set the caregiver code (Settings, Setup lock), so only you can change the robot</source>
        <translation>Définir le code aidant (Réglages, Verrouillage de la configuration), pour que personne d'autre que vous ne puisse modifier le robot</translation>
    </message>
    <message>
        <location filename="../app/firstrunchecklist.cpp" line="156" />
        <source>Give the Bluetooth module its own PIN (HC-06 set-up, below)</source>
        <translation>Donner au module Bluetooth son propre code PIN (configuration du HC-06, ci-dessous)</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::FoodNameFields</name>
    <message>
        <location filename="../app/foodnamefields.cpp" line="35" />
        <source>Bowl %1: not taken: %2.</source>
        <translation>Bol %1 : refusé : %2.</translation>
    </message>
    <message>
        <location filename="../app/foodnamefields.cpp" line="90" />
        <source>Bowl %1: %2.</source>
        <translation>Bol %1 : %2.</translation>
    </message>
    <message>
        <location filename="../app/foodnamefields.cpp" line="96" />
        <source>Bowl %1: kept as the robot hears it, "%2": lower case, no accents.</source>
        <translation>Bol %1 : gardé tel que le robot l'entend, « %2 » : en minuscules, sans accents.</translation>
    </message>
    <message>
        <location filename="../app/foodnamefields.cpp" line="114" />
        <location filename="../core/profilewords.cpp" line="85" />
        <source>Food in bowl %1</source>
        <translation>Aliment du bol %1</translation>
    </message>
    <message>
        <location filename="../app/foodnamefields.cpp" line="116" />
        <source>Bowl %1:</source>
        <translation>Bol %1 :</translation>
    </message>
    <message>
        <location filename="../app/foodnamefields.cpp" line="117" />
        <source>Up to %1 letters a-z, spaces and hyphens; not a command word such as "stop", and not another bowl's name. Enter sends the changed names</source>
        <translation>Jusqu’à %1 lettres a-z, espaces et traits d’union ; aucun ordre comme « stop », pas le nom d’un autre bol. Entrée envoie les noms modifiés</translation>
    </message>
    <message>
        <location filename="../app/foodnamefields.cpp" line="121" />
        <source>Food in bowl %1:</source>
        <translation>Aliment du bol %1 :</translation>
    </message>
    <message>
        <location filename="../app/foodnamefields.cpp" line="122" />
        <source>How the person orders this bowl: up to %1 letters a-z, spaces and hyphens, no command word such as "stop", not another bowl's name</source>
        <translation>Comment la personne demande ce bol : jusqu’à %1 lettres a-z, espaces et traits d’union, aucun ordre comme « stop », pas le nom d’un autre bol</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::InputEventsView</name>
    <message>
        <location filename="../app/inputeventsview.cpp" line="109" />
        <source>Switches and gestures</source>
        <translation>Contacteurs et gestes</translation>
    </message>
    <message>
        <location filename="../app/inputeventsview.cpp" line="110" />
        <source>Input events</source>
        <translation>Événements d'entrée</translation>
    </message>
    <message>
        <location filename="../app/inputeventsview.cpp" line="111" />
        <source>Time</source>
        <translation>Heure</translation>
    </message>
    <message>
        <location filename="../app/inputeventsview.cpp" line="111" />
        <source>Source</source>
        <translation>Source</translation>
    </message>
    <message>
        <location filename="../app/inputeventsview.cpp" line="111" />
        <source>What happened</source>
        <translation>Ce qui s'est passé</translation>
    </message>
    <message>
        <location filename="../app/inputeventsview.cpp" line="112" />
        <source>Latest input events</source>
        <translation>Derniers événements d'entrée</translation>
    </message>
    <message>
        <location filename="../app/inputeventsview.cpp" line="114" />
        <source>What the switches, the gesture sensor and the scan did, latest first, including bounces that were filtered</source>
        <translation>Ce qu'ont fait les contacteurs, le capteur de gestes et le défilement, le plus récent d'abord, rebonds filtrés compris</translation>
    </message>
    <message>
        <location filename="../app/inputeventsview.cpp" line="116" />
        <source>Press a switch or move a hand in front of the sensor: each event shows here</source>
        <translation>Appuyez sur un contacteur ou passez une main devant le capteur : chaque événement s'affiche ici</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::InputTryBox</name>
    <message>
        <location filename="../app/inputtrybox.cpp" line="122" />
        <source>The robot did not take the mode: %1</source>
        <translation>Le robot n'a pas accepté le mode : %1</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="171" />
        <source>Try each way of choosing on the simulated robot: hold a switch button as you would hold the switch, or move a hand in front of its sensor.</source>
        <translation>Essayez chaque façon de choisir sur le robot simulé : maintenez un bouton de contacteur comme vous tiendriez le contacteur, ou passez une main devant son capteur.</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="173" />
        <source>Trying the switches and gestures from here needs the simulated robot (Connect tab). On this robot, press its switches or move a hand in front of its sensor: the events show above.</source>
        <translation>Essayer les contacteurs et les gestes d'ici demande le robot simulé (onglet Connexion). Sur ce robot, appuyez sur ses contacteurs ou passez une main devant son capteur : les événements s'affichent au-dessus.</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="188" />
        <source>Switch 1 steps to the next bowl, switch 2 serves it.</source>
        <translation>Le contacteur 1 passe au bol suivant, le contacteur 2 le sert.</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="190" />
        <source>Press switch 1 to start the scan, and again while it offers the bowl you want.</source>
        <translation>Appuyez sur le contacteur 1 pour lancer le défilement, puis de nouveau quand il propose le bol voulu.</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="192" />
        <source>Swipe to choose a bowl, then hover to serve it.</source>
        <translation>Balayez pour choisir un bol, puis gardez la main immobile pour le servir.</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="194" />
        <source>The robot takes no switch or gesture now: choose a mode to try.</source>
        <translation>Le robot n'accepte pour l'instant ni contacteur ni geste : choisissez un mode à essayer.</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="196" />
        <source>A click is a short press; holding a switch for %1 s stops the arm, even mid-move.</source>
        <translation>Un clic est un appui court ; maintenir un contacteur %1 s arrête le bras, même en plein mouvement.</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="207" />
        <source>Trying the inputs</source>
        <translation>Essayer les entrées</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="208" />
        <source>&amp;Mode on the robot:</source>
        <translation>&amp;Mode sur le robot :</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="209" />
        <location filename="../app/inputtrybox.cpp" line="210" />
        <source>Mode on the robot</source>
        <translation>Mode sur le robot</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="211" />
        <source>How the mode works</source>
        <translation>Fonctionnement du mode</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="212" />
        <source>Trying message</source>
        <translation>Message de l'essai</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="213" />
        <source>Set on the simulated robot to try it; Keep on the robot or Settings &gt; Upload keeps it</source>
        <translation>Réglé sur le robot simulé pour l'essayer ; « Conserver sur le robot » ou Réglages &gt; « Envoyer au robot » le conserve</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="214" />
        <source>No switches, no gestures</source>
        <translation>Ni contacteurs ni gestes</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="214" />
        <source>Two switches: step and serve</source>
        <translation>Deux contacteurs : passer et servir</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="215" />
        <source>One switch, scanning</source>
        <translation>Un contacteur, avec défilement</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="215" />
        <source>Gestures</source>
        <translation>Gestes</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="215" />
        <source>Two switches and gestures</source>
        <translation>Deux contacteurs et gestes</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="216" />
        <source>One switch scanning, and gestures</source>
        <translation>Un contacteur avec défilement, et gestes</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="220" />
        <source>Switch %1</source>
        <translation>Contacteur %1</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="221" />
        <source>Press simulated switch %1</source>
        <translation>Appuyer sur le contacteur simulé %1</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="223" />
        <source>Contacts bounce</source>
        <translation>Les contacts rebondissent</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="224" />
        <source>A real switch's contacts bounce for a few milliseconds; the robot filters it</source>
        <translation>Les contacts d'un vrai contacteur rebondissent quelques millisecondes ; le robot le filtre</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="225" />
        <source>Swipe left</source>
        <translation>Balayage vers la gauche</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="226" />
        <source>Swipe right</source>
        <translation>Balayage vers la droite</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="227" />
        <source>Hover</source>
        <translation>Main immobile</translation>
    </message>
    <message>
        <location filename="../app/inputtrybox.cpp" line="228" />
        <source>A hand held still in front of the sensor</source>
        <translation>Une main immobile devant le capteur</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::LivePanel</name>
    <message>
        <location filename="../app/livepanel.cpp" line="117" />
        <source>Starting</source>
        <translation>Démarrage</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="118" />
        <source>Idle</source>
        <translation>Inactif</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="119" />
        <source>Jogging</source>
        <translation>Déplacement manuel</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="120" />
        <source>Moving</source>
        <translation>En mouvement</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="121" />
        <source>Scooping</source>
        <translation>Ramassage</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="122" />
        <source>Carrying</source>
        <translation>Transport</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="123" />
        <source>Approaching</source>
        <translation>Approche</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="124" />
        <source>At the mouth (waiting)</source>
        <translation>À la bouche (en attente)</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="125" />
        <source>Eating</source>
        <translation>Repas en cours</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="126" />
        <source>Returning</source>
        <translation>Retour</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="127" />
        <source>Held</source>
        <translation>En pause</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="129" />
        <location filename="../app/livereadouts.cpp" line="106" />
        <source>Unknown state</source>
        <translation>État inconnu</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="96" />
        <location filename="../app/livereadouts.cpp" line="195" />
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="97" />
        <location filename="../app/livereadouts.cpp" line="117" />
        <source>No spoonful yet</source>
        <translation>Aucune cuillerée pour l'instant</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="98" />
        <source>Presence: unknown</source>
        <translation>Présence : inconnue</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="99" />
        <source>Distance sensor: unknown</source>
        <translation>Capteur de distance : inconnu</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="100" />
        <source>Settings: unknown</source>
        <translation>Réglages : inconnus</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="101" />
        <source>Robot memory: unknown</source>
        <translation>Mémoire du robot : inconnue</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="222" />
        <source>Distance: –</source>
        <translation>Distance : –</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="223" />
        <source>Spoon: –</source>
        <translation>Cuillère : –</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="111" />
        <source>Bowl %1</source>
        <translation>Bol %1</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="112" />
        <source>Bowl %1: %2</source>
        <translation>Bol %1 : %2</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="114" />
        <source>Last spoonful: bowl %1</source>
        <translation>Dernière cuillerée : bol %1</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="115" />
        <source>Last spoonful: bowl %1 (%2)</source>
        <translation>Dernière cuillerée : bol %1 (%2)</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="122" />
        <source>Presence: unknown (no sensor reading)</source>
        <translation>Présence : inconnue (aucune mesure du capteur)</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="124" />
        <source>Someone is at the spoon</source>
        <translation>Quelqu'un est devant la cuillère</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="125" />
        <source>Nobody at the spoon</source>
        <translation>Personne devant la cuillère</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="126" />
        <source>Distance sensor working</source>
        <translation>Capteur de distance opérationnel</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="127" />
        <source>⚠ Distance sensor not answering: the arm will not go to the mouth</source>
        <translation>⚠ Le capteur de distance ne répond pas : le bras n'ira pas à la bouche</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="129" />
        <source>⚠ Unsaved changes: not yet stored on the robot</source>
        <translation>⚠ Modifications non enregistrées : pas encore stockées sur le robot</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="130" />
        <source>Settings stored on the robot</source>
        <translation>Réglages enregistrés sur le robot</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="132" />
        <source>⚠ The robot's memory was bad at start-up: it is using defaults</source>
        <translation>⚠ La mémoire du robot était corrompue au démarrage : il utilise les valeurs par défaut</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="133" />
        <source>Robot memory good</source>
        <translation>Mémoire du robot correcte</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="194" />
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="227" />
        <source>Distance: %1</source>
        <translation>Distance : %1</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="228" />
        <source>Distance: nothing in range</source>
        <translation>Distance : rien à portée</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="245" />
        <source>Connecting to the robot…</source>
        <translation>Connexion au robot…</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="246" />
        <source>Reading the robot's settings.</source>
        <translation>Lecture des réglages du robot.</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="249" />
        <source>This robot's firmware does not match the console</source>
        <translation>Le micrologiciel de ce robot ne correspond pas à la console</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="215" />
        <location filename="../app/livepanel.cpp" line="253" />
        <source>No robot connected</source>
        <translation>Aucun robot connecté</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="230" />
        <source>Spoon: x %1, y %2, z %3</source>
        <translation>Cuillère : x %1, y %2, z %3</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="255" />
        <source>Trying to reach the robot…</source>
        <translation>Tentative de connexion au robot…</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="256" />
        <source>Trying again: %1</source>
        <translation>Nouvelle tentative : %1</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="258" />
        <source>Connect to a robot (or the simulated robot) to watch it work.</source>
        <translation>Connectez-vous à un robot (ou au robot simulé) pour le voir travailler.</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="269" />
        <source>Connection</source>
        <translation>Connexion</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="270" />
        <source>Connection details</source>
        <translation>Détails de la connexion</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="75" />
        <location filename="../app/livereadouts.cpp" line="76" />
        <source>Feeding cycle</source>
        <translation>Cycle de repas</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="77" />
        <source>Cycle state</source>
        <translation>État du cycle</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="78" />
        <source>Bowl and food</source>
        <translation>Bol et aliment</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="79" />
        <source>Presence</source>
        <translation>Présence</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="80" />
        <source>Distance sensor</source>
        <translation>Capteur de distance</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="81" />
        <source>Unsaved changes</source>
        <translation>Modifications non enregistrées</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="82" />
        <source>Robot memory</source>
        <translation>Mémoire du robot</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="200" />
        <location filename="../app/livereadouts.cpp" line="201" />
        <source>Joints</source>
        <translation>Articulations</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="202" />
        <source>Base</source>
        <translation>Base</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="202" />
        <source>Shoulder</source>
        <translation>Épaule</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="203" />
        <source>Elbow</source>
        <translation>Coude</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="203" />
        <source>Wrist pitch</source>
        <translation>Inclinaison du poignet</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="204" />
        <source>Wrist roll</source>
        <translation>Rotation du poignet</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="204" />
        <source>Gripper</source>
        <translation>Pince</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="208" />
        <source>%1 joint</source>
        <translation>Articulation : %1</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="209" />
        <source>%1 angle</source>
        <translation>%1 : angle</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="210" />
        <source>%1 angle gauge</source>
        <translation>%1 : jauge d'angle</translation>
    </message>
    <message>
        <location filename="../app/livereadouts.cpp" line="211" />
        <source>%1: %2° to %3°</source>
        <translation>%1 : de %2° à %3°</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="271" />
        <location filename="../app/livepanel.cpp" line="280" />
        <source>ZX distance</source>
        <translation>Distance ZX</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="272" />
        <source>sensor units, larger is farther</source>
        <translation>unités du capteur, plus grand = plus loin</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="273" />
        <source>distance</source>
        <translation>distance</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="274" />
        <source>presence</source>
        <translation>présence</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="275" />
        <source>mouth stop</source>
        <translation>arrêt à la bouche</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="276" />
        <source>ZX distance plot</source>
        <translation>Courbe de la distance ZX</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="278" />
        <source>The ZX sensor's distance over time; the dashed lines are the presence threshold and the taught mouth distance; gaps mean nothing was in range</source>
        <translation>La distance mesurée par le capteur ZX au fil du temps ; les lignes pointillées sont le seuil de présence et la distance de la bouche mémorisée ; les interruptions signifient que rien n'était à portée</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="282" />
        <location filename="../app/livepanel.cpp" line="294" />
        <source>Spoon position</source>
        <translation>Position de la cuillère</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="288" />
        <source>inches</source>
        <translation>pouces</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="288" />
        <source>millimetres</source>
        <translation>millimètres</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="289" />
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="290" />
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="291" />
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="292" />
        <source>Spoon position plot</source>
        <translation>Courbe de la position de la cuillère</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="293" />
        <source>The spoon tip's x, y and z over time, in the arm's base frame</source>
        <translation>Les coordonnées x, y et z de la pointe de la cuillère au fil du temps, dans le repère de la base du bras</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="296" />
        <source>Plot &amp;history:</source>
        <translation>&amp;Historique des courbes :</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="297" />
        <source>Plot history</source>
        <translation>Historique des courbes</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="298" />
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="299" />
        <source>Plot history in seconds</source>
        <translation>Historique des courbes en secondes</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="300" />
        <source>How many seconds the plots show</source>
        <translation>Nombre de secondes affichées par les courbes</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="301" />
        <source>Live view</source>
        <translation>Vue en direct</translation>
    </message>
    <message>
        <location filename="../app/livepanel.cpp" line="302" />
        <source>Robot state in words</source>
        <translation>État du robot en toutes lettres</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::MainWindow</name>
    <message>
        <location filename="../app/mainwindow.cpp" line="113" />
        <source>Stop sent.</source>
        <translation>Arrêt envoyé.</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="138" />
        <source>Resumed.</source>
        <translation>Repris.</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="138" />
        <source>Not resumed: %1.</source>
        <translation>Non repris : %1.</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="238" />
        <source>Keyboard</source>
        <translation>Clavier</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="239" />
        <source>Esc: Stop, from anywhere, even while typing.
Space: Stop, except in a text field, where it types a space.
Enter: press the focused button (Space is Stop).
Ctrl+R: Resume after a stop.
Ctrl+1 ... Ctrl+6: Connect, Live, Teach, Settings, Voice, Traffic.
Tab, Shift+Tab: move between controls; Alt + underlined letter: that control.</source>
        <translation>Échap : Arrêter, de n'importe où, même pendant la saisie.
Espace : Arrêter, sauf dans un champ de texte, où il tape une espace.
Entrée : appuie sur le bouton qui a le focus (Espace, c'est Arrêter).
Ctrl+R : Reprendre après un arrêt.
Ctrl+1 ... Ctrl+6 : Connexion, En direct, Apprentissage, Réglages, Voix, Trafic.
Tab, Maj+Tab : passer d'une commande à l'autre ; Alt + lettre soulignée : cette commande.</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="245" />
        <source>Ctrl++, Ctrl+-, Ctrl+0: larger, smaller, normal text.</source>
        <translation>Ctrl++, Ctrl+-, Ctrl+0 : texte plus grand, plus petit, normal.</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="248" />
        <source>About Spoonful Console</source>
        <translation>À propos de Spoonful Console</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="249" />
        <source>Spoonful Console

Teach, watch and relay voice to a Spoonful feeding robot, or to the simulated one.
Open software.</source>
        <translation>Spoonful Console

Apprenez, surveillez et transmettez la voix à un robot d'aide au repas Spoonful, ou au robot simulé.
Logiciel libre.</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="257" />
        <source>Spoonful Console</source>
        <translation>Spoonful Console</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="258" />
        <source>Connect</source>
        <translation>Connexion</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="258" />
        <source>Live</source>
        <translation>En direct</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="258" />
        <source>Teach</source>
        <translation>Apprentissage</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="258" />
        <source>Settings</source>
        <translation>Réglages</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="259" />
        <source>Voice</source>
        <translation>Voix</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="259" />
        <source>Traffic</source>
        <translation>Trafic</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="262" />
        <source>%1 (Ctrl+%2)</source>
        <translation>%1 (Ctrl+%2)</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="265" />
        <source>Views</source>
        <translation>Vues</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="266" />
        <source>Connection status</source>
        <translation>État de la connexion</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="267" />
        <source>Factory PIN: set the module up</source>
        <translation>Code PIN d'usine : configurez le module</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="268" />
        <source>The robot's module may have its factory PIN: go to its set-up</source>
        <translation>Le module du robot a peut-être encore son code PIN d'usine : allez à sa configuration</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="270" />
        <source>&amp;Robot</source>
        <translation>&amp;Robot</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="271" />
        <source>&amp;Stop</source>
        <translation>&amp;Arrêter</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="271" />
        <source>Esc, Space</source>
        <translation>Échap, Espace</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="272" />
        <source>R&amp;esume</source>
        <translation>Re&amp;prendre</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="273" />
        <source>Connect to the s&amp;imulated robot</source>
        <translation>Se connecter au robot &amp;simulé</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="274" />
        <source>&amp;Disconnect</source>
        <translation>&amp;Déconnecter</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="275" />
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="276" />
        <source>&amp;View</source>
        <translation>A&amp;ffichage</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="277" />
        <source>Len&amp;gths in</source>
        <translation>Lon&amp;gueurs en</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="278" />
        <source>&amp;Inches (as the paper)</source>
        <translation>&amp;Pouces (comme l'article)</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="279" />
        <source>&amp;Millimetres</source>
        <translation>&amp;Millimètres</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="280" />
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="281" />
        <source>&amp;System language</source>
        <translation>Langue du &amp;système</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="282" />
        <source>&amp;Help</source>
        <translation>Aid&amp;e</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="283" />
        <source>&amp;Keyboard</source>
        <translation>&amp;Clavier</translation>
    </message>
    <message>
        <location filename="../app/mainwindow.cpp" line="284" />
        <source>&amp;About</source>
        <translation>À &amp;propos</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::PlotExport</name>
    <message>
        <location filename="../app/plotexport.cpp" line="47" />
        <source>Could not save %1: %2</source>
        <translation>Impossible d'enregistrer %1 : %2</translation>
    </message>
    <message>
        <location filename="../app/plotexport.cpp" line="64" />
        <source>Save the plot's data</source>
        <translation>Enregistrer les données du graphique</translation>
    </message>
    <message>
        <location filename="../app/plotexport.cpp" line="64" />
        <source>Save the plot's picture</source>
        <translation>Enregistrer l'image du graphique</translation>
    </message>
    <message>
        <location filename="../app/plotexport.cpp" line="66" />
        <source>CSV files (*.csv)</source>
        <translation>Fichiers CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../app/plotexport.cpp" line="66" />
        <source>PNG images (*.png)</source>
        <translation>Images PNG (*.png)</translation>
    </message>
    <message>
        <location filename="../app/plotexport.cpp" line="71" />
        <source>Not saved</source>
        <translation>Non enregistré</translation>
    </message>
    <message>
        <location filename="../app/plotexport.cpp" line="121" />
        <source>Could not draw the plot into a picture.</source>
        <translation>Impossible de dessiner le graphique dans une image.</translation>
    </message>
    <message>
        <location filename="../app/plotexport.cpp" line="136" />
        <source>Save data as &amp;CSV...</source>
        <translation>Enregistrer les données en &amp;CSV...</translation>
    </message>
    <message>
        <location filename="../app/plotexport.cpp" line="138" />
        <source>Save picture as &amp;PNG...</source>
        <translation>Enregistrer l'image en &amp;PNG...</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::RehearseBox</name>
    <message>
        <location filename="../app/rehearsebox.cpp" line="192" />
        <source>The robot lost its distance sensor: it will not go to the mouth, and holds a spoonful on its way (Fault)</source>
        <translation>Le robot a perdu son capteur de distance : il n'ira pas à la bouche et arrête en chemin une cuillerée (Défaut)</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="194" />
        <source>The robot has its distance sensor again</source>
        <translation>Le robot a retrouvé son capteur de distance</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="248" />
        <source>Rehearse</source>
        <translation>Répéter</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="249" />
        <source>Play the person and the faults on the simulated robot, and watch what the robot does</source>
        <translation>Jouez la personne et les défauts sur le robot simulé, et regardez ce que fait le robot</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="250" />
        <source>Rehearsing the person and the faults needs the simulated robot (Connect tab).</source>
        <translation>Répéter la personne et les défauts demande le robot simulé (onglet Connexion).</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="251" />
        <source>The person:</source>
        <translation>La personne :</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="252" />
        <source>Eats by themselves</source>
        <translation>Mange seule</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="252" />
        <source>Lean in</source>
        <translation>Se pencher</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="252" />
        <source>Eat one spoonful</source>
        <translation>Manger une cuillerée</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="253" />
        <source>Draw back</source>
        <translation>Se reculer</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="253" />
        <source>Go away</source>
        <translation>S'en aller</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="253" />
        <source>Come back</source>
        <translation>Revenir</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="255" />
        <source>Comes to every spoonful at the mouth, eats and draws back, as the simulated robot starts</source>
        <translation>Vient à chaque cuillerée à la bouche, mange et se recule, comme au démarrage du robot simulé</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="256" />
        <source>Leans in to the spoon and stays: the robot waits at the mouth while they are there</source>
        <translation>Se penche vers la cuillère et reste : le robot attend à la bouche tant qu'elle est là</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="257" />
        <source>Waits for the next spoonful at the mouth, eats it and sits back</source>
        <translation>Attend la prochaine cuillerée à la bouche, la mange et se recule</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="258" />
        <source>Sits back, out of reach of the spoon: the robot returns after the draw-back time</source>
        <translation>Se recule, hors de portée de la cuillère : le robot revient après le délai de recul</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="259" />
        <source>Leaves: nothing is in front of the sensor</source>
        <translation>Part : plus rien devant le capteur</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="260" />
        <source>Sits down again in front of the sensor, not leaning in</source>
        <translation>Se rassoit devant le capteur, sans se pencher</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="265" />
        <source>Faults:</source>
        <translation>Défauts :</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="266" />
        <source>Distance sensor unplugged</source>
        <translation>Capteur de distance débranché</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="267" />
        <source>Pulls the sensor's cable out (checked), or puts it back</source>
        <translation>Débranche le câble du capteur (coché), ou le rebranche</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="268" />
        <source>Reset the robot</source>
        <translation>Réinitialiser le robot</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="269" />
        <source>As its reset button or a power dip: the robot starts again, the arm stays where it is</source>
        <translation>Comme son bouton de réinitialisation ou une baisse de tension : le robot redémarre, le bras reste où il est</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="270" />
        <source>Rehearsing</source>
        <translation>Répétition</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="271" />
        <source>The person</source>
        <translation>La personne</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="272" />
        <source>Faults</source>
        <translation>Défauts</translation>
    </message>
    <message>
        <location filename="../app/rehearsebox.cpp" line="273" />
        <source>What the robot did</source>
        <translation>Ce que le robot a fait</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::SettingsPanel</name>
    <message>
        <location filename="../app/settingspanel.cpp" line="36" />
        <source>No profile could be opened or made: %1</source>
        <translation>Aucun profil n'a pu être ouvert ni créé : %1</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="50" />
        <source>Uploading: %1 of %2 changes sent…</source>
        <translation>Envoi : %1 modifications sur %2 envoyées…</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="24" />
        <source>Servo &amp;speed:</source>
        <translation>&amp;Vitesse des servos :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="25" />
        <source>Slower &amp;approach near the mouth:</source>
        <translation>&amp;Approche ralentie près de la bouche :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="27" />
        <source>&amp;Presence threshold (ZX distance):</source>
        <translation>Seuil de présence (distance &amp;ZX) :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="28" />
        <source>&amp;Draw-back time:</source>
        <translation>&amp;Délai de recul :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="30" />
        <source>Closest face at the &amp;mouth (ZX distance, 0: off):</source>
        <translation>Visage le plus proche à la &amp;bouche (distance ZX, 0 : désactivé) :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="31" />
        <source>&amp;Wait at the mouth (0: for ever):</source>
        <translation>Attente à la bouche (0 : &amp;sans limite) :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="32" />
        <source>&amp;Bowls in use:</source>
        <translation>Bols &amp;utilisés :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="33" />
        <source>&amp;Table plane (height in the base frame):</source>
        <translation>Plan de la table (&amp;hauteur dans le repère de la base) :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="34" />
        <source>Base offset:</source>
        <translation>Décalage de la base :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="35" />
        <source>Shoulder offset:</source>
        <translation>Décalage de l'épaule :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="36" />
        <source>Elbow offset:</source>
        <translation>Décalage du coude :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="37" />
        <source>Wrist offset:</source>
        <translation>Décalage du poignet :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="38" />
        <source>Base direction:</source>
        <translation>Sens de la base :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="39" />
        <source>Shoulder direction:</source>
        <translation>Sens de l'épaule :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="40" />
        <source>Elbow direction:</source>
        <translation>Sens du coude :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="41" />
        <source>Wrist direction:</source>
        <translation>Sens du poignet :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="42" />
        <source>Accessibility switches:</source>
        <translation>Contacteurs d’accessibilité :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="43" />
        <source>Gestures at the ZX sensor:</source>
        <translation>Gestes devant le capteur ZX :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="44" />
        <source>Switch contact settles within:</source>
        <translation>Le contact du contacteur se stabilise en :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="45" />
        <source>Press held to stop the arm:</source>
        <translation>Appui maintenu qui arrête le bras :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="46" />
        <source>Scanning: time on each bowl:</source>
        <translation>Défilement : temps sur chaque bol :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="47" />
        <source>Hover held to serve:</source>
        <translation>Main immobile pour servir :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="48" />
        <source>Nod toward the bowl (0: none):</source>
        <translation>Signe vers le bol (0 : aucun) :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="133" />
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="151" />
        <source> deg/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="152" />
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="157" />
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="158" />
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="134" />
        <source> in</source>
        <translation> po</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="164" />
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="91" />
        <source>Profile</source>
        <translation>Profil</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="93" />
        <source>Profile in use</source>
        <translation>Profil utilisé</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="94" />
        <source>Switch to another profile (person and setting)</source>
        <translation>Passer à un autre profil (personne et lieu)</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="95" />
        <source>&amp;Name:</source>
        <translation>&amp;Nom :</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="98" />
        <source>N&amp;otes:</source>
        <translation>N&amp;otes :</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="99" />
        <source>Profile name</source>
        <translation>Nom du profil</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="100" />
        <source>Person</source>
        <translation>Personne</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="101" />
        <source>Setting, e.g. bed or wheelchair</source>
        <translation>Lieu, par ex. lit ou fauteuil roulant</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="102" />
        <source>bed, wheelchair, table…</source>
        <translation>lit, fauteuil roulant, table…</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="103" />
        <source>Notes</source>
        <translation>Notes</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="105" />
        <source>Name of the new profile</source>
        <translation>Nom du nouveau profil</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="106" />
        <source>name</source>
        <translation>nom</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="108" />
        <source>the robot's values</source>
        <translation>les valeurs du robot</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="109" />
        <source>a copy of this profile</source>
        <translation>une copie de ce profil</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="110" />
        <source>factory defaults</source>
        <translation>les réglages d'usine</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="111" />
        <source>What the new profile starts from</source>
        <translation>Point de départ du nouveau profil</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="112" />
        <source>&amp;Create</source>
        <translation>&amp;Créer</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="113" />
        <source>Create the new profile</source>
        <translation>Créer le nouveau profil</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="114" />
        <source>&amp;Import…</source>
        <translation>I&amp;mporter…</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="115" />
        <source>Import a profile file</source>
        <translation>Importer un fichier de profil</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="116" />
        <source>E&amp;xport…</source>
        <translation>E&amp;xporter…</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="117" />
        <source>Export this profile to a file</source>
        <translation>Exporter ce profil dans un fichier</translation>
    </message>
    <message>
        <location filename="../app/settinggroupbox.cpp" line="119" />
        <source>Motion</source>
        <translation>Mouvement</translation>
    </message>
    <message>
        <location filename="../app/settinggroupbox.cpp" line="119" />
        <source>At the mouth</source>
        <translation>À la bouche</translation>
    </message>
    <message>
        <location filename="../app/settinggroupbox.cpp" line="120" />
        <source>Bowls and table</source>
        <translation>Bols et table</translation>
    </message>
    <message>
        <location filename="../app/settinggroupbox.cpp" line="120" />
        <source>Choosing without speech</source>
        <translation>Choisir sans parler</translation>
    </message>
    <message>
        <location filename="../app/settinggroupbox.cpp" line="121" />
        <source>Calibration</source>
        <translation>Calibrage</translation>
    </message>
    <message>
        <location filename="../app/settinggroupbox.cpp" line="124" />
        <source>Servo reading at which each joint's model angle is zero, and whether the servo turns the model's way (docs/kinematics.md)</source>
        <translation>Valeur lue sur le servo pour laquelle l'angle de chaque articulation dans le modèle vaut zéro, et si le servo tourne dans le sens du modèle (docs/kinematics.md)</translation>
    </message>
    <message>
        <location filename="../app/settinggroupbox.cpp" line="131" />
        <source>Robot setting "%1", %2 to %3</source>
        <translation>Réglage du robot « %1 », de %2 à %3</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="182" />
        <source>+1 (turns the model's way)</source>
        <translation>+1 (tourne dans le sens du modèle)</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="172" />
        <source>None</source>
        <translation>Aucun</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="173" />
        <source>One: the robot offers each bowl in turn, a press serves</source>
        <translation>Un : le robot propose chaque bol à tour de rôle, un appui sert</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="175" />
        <source>Two: one steps through the bowls, the other serves</source>
        <translation>Deux : l’un passe d’un bol à l’autre, l’autre sert</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="178" />
        <source>Off (a person eating moves their head)</source>
        <translation>Désactivés (une personne qui mange bouge la tête)</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="179" />
        <source>On: a swipe chooses a bowl, a held hover serves it</source>
        <translation>Activés : un balayage choisit un bol, la main immobile le sert</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="183" />
        <source>-1 (mounted the other way round)</source>
        <translation>-1 (monté à l'envers)</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="26" />
        <source>Part of the way taken slowl&amp;y:</source>
        <translation>Part du tra&amp;jet faite lentement :</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="92" />
        <source>Pro&amp;file:</source>
        <translation>Pro&amp;fil :</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="96" />
        <source>P&amp;erson:</source>
        <translation>&amp;Personne :</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="97" />
        <source>Settin&amp;g:</source>
        <translation>L&amp;ieu :</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="104" />
        <source>New p&amp;rofile:</source>
        <translation>Nouveau p&amp;rofil :</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="107" />
        <source>from</source>
        <translation>basé sur</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="60" />
        <source>Detai&amp;ls</source>
        <translation>Dé&amp;tails</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="61" />
        <source>Show the differences</source>
        <translation>Afficher les différences</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="62" />
        <source>Ta&amp;ke the robot's values</source>
        <translation>Récupérer &amp;les valeurs du robot</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="63" />
        <source>Take the robot's values into this profile</source>
        <translation>Copier les valeurs du robot dans ce profil</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="64" />
        <source>The robot is the source of truth: copy what it holds into this profile</source>
        <translation>Le robot fait foi : copier dans ce profil ce qu'il contient</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="65" />
        <source>What</source>
        <translation>Élément</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="65" />
        <source>This profile</source>
        <translation>Ce profil</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="66" />
        <source>The robot</source>
        <translation>Le robot</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="67" />
        <source>Differences between this profile and the robot</source>
        <translation>Différences entre ce profil et le robot</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="158" />
        <source>&amp;Upload to robot</source>
        <translation>&amp;Envoyer au robot</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="159" />
        <source>Upload this profile to the robot and save it there</source>
        <translation>Envoyer ce profil au robot et l'y enregistrer</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="160" />
        <source>Sends every value and pose that differs, then saves them in the robot's memory</source>
        <translation>Envoie chaque valeur et pose qui diffère, puis les enregistre dans la mémoire du robot</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="144" />
        <source>The profile folder cannot be read: %1</source>
        <translation>Impossible de lire le dossier des profils : %1</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="146" />
        <source>These files in %1 could not be read and are left as they are:
%2</source>
        <translation>Ces fichiers de %1 n'ont pas pu être lus et sont laissés tels quels :
%2</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="89" />
        <source>1 difference with the robot</source>
        <translation>1 différence avec le robot</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="90" />
        <source>%1 differences with the robot</source>
        <translation>%1 différences avec le robot</translation>
    </message>
    <message>
        <location filename="../app/settinggroupbox.cpp" line="230" />
        <source>The robot has %1</source>
        <translation>Sur le robot : %1</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="155" />
        <source>Feeding</source>
        <translation>Repas</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="156" />
        <source>Choosing and calibration</source>
        <translation>Choix et étalonnage</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="157" />
        <source>Profile, lock and firmware</source>
        <translation>Profil, verrou et firmware</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="214" />
        <source>No robot connected: this profile can be edited here and uploaded later.</source>
        <translation>Aucun robot connecté : ce profil peut être modifié ici et envoyé plus tard.</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="218" />
        <source>Reading the robot's settings…</source>
        <translation>Lecture des réglages du robot…</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="221" />
        <source>The robot's firmware does not speak this console's protocol.</source>
        <translation>Le micrologiciel du robot ne parle pas le protocole de cette console.</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="225" />
        <source>The robot holds this profile.</source>
        <translation>Le robot a les valeurs de ce profil.</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="227" />
        <source>The robot holds other values than this profile: upload the profile, or take the robot's values.</source>
        <translation>Le robot a d'autres valeurs que ce profil : envoyez le profil ou récupérez les valeurs du robot.</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="230" />
        <source>The robot has changes that are not yet in its memory (they are lost at power-off until an upload or "Keep on the robot").</source>
        <translation>Le robot a des modifications qui ne sont pas encore dans sa mémoire (elles sont perdues à l'extinction, sauf après un envoi ou « Conserver sur le robot »).</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="233" />
        <source>The robot's memory held no valid settings at start-up: it runs on factory defaults.</source>
        <translation>La mémoire du robot ne contenait aucun réglage valide au démarrage : il fonctionne avec les réglages d'usine.</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="176" />
        <location filename="../app/settinggroupbox.cpp" line="240" />
        <source>Not changed: %1</source>
        <translation>Non modifié : %1</translation>
    </message>
    <message>
        <location filename="../app/settinggroupbox.cpp" line="257" />
        <source>Not changed yet: %1</source>
        <translation>Pas encore modifié : %1</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="193" />
        <source>Profile "%1" created and opened.</source>
        <translation>Profil « %1 » créé et ouvert.</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="205" />
        <source>Not opened: %1</source>
        <translation>Non ouvert : %1</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="210" />
        <source>Profile "%1" opened.</source>
        <translation>Profil « %1 » ouvert.</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="217" />
        <source>Import a profile</source>
        <translation>Importer un profil</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="219" />
        <source>Spoonful profiles (*.json);;All files (*)</source>
        <translation>Profils Spoonful (*.json);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="236" />
        <source>Export this profile</source>
        <translation>Exporter ce profil</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="239" />
        <source>Spoonful profiles (*.json)</source>
        <translation>Profils Spoonful (*.json)</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="257" />
        <source>Not imported: %1</source>
        <translation>Non importé : %1</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="262" />
        <source>Imported as "%1" and opened.</source>
        <translation>Importé sous le nom « %1 » et ouvert.</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="275" />
        <source>Exported to %1.</source>
        <translation>Exporté vers %1.</translation>
    </message>
    <message>
        <location filename="../app/profilebox.cpp" line="276" />
        <source>Not exported: %1</source>
        <translation>Non exporté : %1</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="262" />
        <source>Uploading…</source>
        <translation>Envoi en cours…</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="267" />
        <source>Uploaded: %1.</source>
        <translation>Envoyé : %1.</translation>
    </message>
    <message>
        <location filename="../app/settingspanel.cpp" line="267" />
        <source>Not uploaded: %1</source>
        <translation>Non envoyé : %1</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="102" />
        <source>This profile now holds the robot's values.</source>
        <translation>Ce profil contient maintenant les valeurs du robot.</translation>
    </message>
    <message>
        <location filename="../app/differencebanner.cpp" line="103" />
        <source>Not taken: %1</source>
        <translation>Non récupérées : %1</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::SlowTry</name>
    <message>
        <location filename="../app/slowtry.cpp" line="43" />
        <source>A try is under way: wait for it to end, or stop it.</source>
        <translation>Un essai est en cours : attendez qu'il se termine ou arrêtez-le.</translation>
    </message>
    <message>
        <location filename="../app/slowtry.cpp" line="56" />
        <source>The robot refused the try: %1</source>
        <translation>Le robot a refusé l'essai : %1</translation>
    </message>
    <message>
        <location filename="../app/slowtry.cpp" line="65" />
        <source>Trying at %1 deg/s; the speed goes back to %2 deg/s afterwards.</source>
        <translation>Essai à %1 °/s ; la vitesse revient ensuite à %2 °/s.</translation>
    </message>
    <message>
        <location filename="../app/slowtry.cpp" line="66" />
        <source>Trying at the robot's speed (%1 deg/s).</source>
        <translation>Essai à la vitesse du robot (%1 °/s).</translation>
    </message>
    <message>
        <location filename="../app/slowtry.cpp" line="78" />
        <source>Could not slow the robot down for the try: %1</source>
        <translation>Impossible de ralentir le robot pour l'essai : %1</translation>
    </message>
    <message>
        <location filename="../app/slowtry.cpp" line="127" />
        <source>Try over: the speed goes back to %1 deg/s.</source>
        <translation>Essai terminé : la vitesse revient à %1 °/s.</translation>
    </message>
    <message>
        <location filename="../app/slowtry.cpp" line="127" />
        <source>Try over.</source>
        <translation>Essai terminé.</translation>
    </message>
    <message>
        <location filename="../app/slowtry.cpp" line="150" />
        <source>Try over: the speed is back to %1 deg/s.</source>
        <translation>Essai terminé : la vitesse est revenue à %1 °/s.</translation>
    </message>
    <message>
        <location filename="../app/slowtry.cpp" line="162" />
        <source>The robot is still at the try speed, %1 deg/s (%2); %3 deg/s goes back as soon as it takes it.</source>
        <translation>Le robot est encore à la vitesse d’essai, %1 °/s (%2) ; %3 °/s revient dès qu’il l’accepte.</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::SpeechBox</name>
    <message>
        <location filename="../app/speechbox.cpp" line="101" />
        <source>Microphone</source>
        <translation>Microphone</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="102" />
        <source>&amp;Listen:</source>
        <translation>Éco&amp;ute :</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="105" />
        <source>Off</source>
        <translation>Désactivée</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="105" />
        <source>Push to talk</source>
        <translation>Appuyer pour parler</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="105" />
        <source>Hands-free</source>
        <translation>Mains libres</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="107" />
        <source>How the console listens</source>
        <translation>Comment la console écoute</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="108" />
        <source>Hold to &amp;talk</source>
        <translation>Main&amp;tenir pour parler</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="109" />
        <source>Hold while speaking</source>
        <translation>Maintenez appuyé pendant que vous parlez</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="110" />
        <source>&amp;Confidence needed:</source>
        <translation>C&amp;onfiance requise :</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="111" />
        <source>Below this the console shows what it heard and sends nothing</source>
        <translation>En dessous, la console affiche ce qu'elle a entendu et n'envoie rien</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="112" />
        <source>Confidence needed to send</source>
        <translation>Confiance requise pour envoyer</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="116" />
        <source>Speak c&amp;onfirmations</source>
        <translation>Confirmations &amp;vocales</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="117" />
        <source>Say aloud what the robot does</source>
        <translation>Dire à voix haute ce que fait le robot</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="146" />
        <source>Listening (US English: the only speech model Debian ships).</source>
        <translation>Écoute en cours (anglais américain : le seul modèle vocal fourni par Debian).</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="148" />
        <source>Speak a food or "stop"; what is heard is sent as a typed phrase is.</source>
        <translation>Dites un aliment ou « stop » ; ce qui est entendu est envoyé comme une phrase saisie.</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="172" />
        <source>Heard: "%1" (%2 % sure)</source>
        <translation>Entendu : « %1 » (sûr à %2 %)</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="176" />
        <source>serve bowl %1: %2</source>
        <translation>servir le bol %1 : %2</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="177" />
        <source>stop</source>
        <translation>arrêter</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="178" />
        <source>resume</source>
        <translation>reprendre</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="179" />
        <source>ask: %1 or %2</source>
        <translation>demander : %1 ou %2</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="185" />
        <source>Sending: %1</source>
        <translation>Envoi : %1</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="188" />
        <source>Not sent: only %1 % sure of "%2" (%3 % needed)</source>
        <translation>Non envoyé : sûr à seulement %1 % de « %2 » (%3 % requis)</translation>
    </message>
    <message>
        <location filename="../app/speechbox.cpp" line="191" />
        <source>Not sent: no order in what was heard</source>
        <translation>Non envoyé : aucune demande dans ce qui a été entendu</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::StopBar</name>
    <message>
        <location filename="../app/stopbar.cpp" line="59" />
        <source>Starting up: rising slowly to rest</source>
        <translation>Démarrage : remonte lentement au repos</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="62" />
        <source>Ready, at rest</source>
        <translation>Prêt, au repos</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="62" />
        <source>Ready, away from rest</source>
        <translation>Prêt, hors du repos</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="64" />
        <source>Jogging</source>
        <translation>Déplacement manuel</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="66" />
        <source>Moving to a pose</source>
        <translation>Vers une pose</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="68" />
        <source>Scooping food</source>
        <translation>Prend de la nourriture</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="68" />
        <source>Scooping %1</source>
        <translation>Prend : %1</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="70" />
        <source>Carrying to the mouth</source>
        <translation>Vers la bouche</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="70" />
        <source>Carrying %1 to the mouth</source>
        <translation>Apporte %1 à la bouche</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="72" />
        <source>Approaching the mouth slowly</source>
        <translation>S'approche lentement de la bouche</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="74" />
        <source>At the mouth, waiting for the person</source>
        <translation>À la bouche, attend la personne</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="76" />
        <source>Eating: waiting until the person draws back</source>
        <translation>Repas : attend que la personne recule</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="78" />
        <source>Returning to rest</source>
        <translation>Retour au repos</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="80" />
        <source>Stopped. Resume continues, any other command starts afresh.</source>
        <translation>Arrêté. Reprendre continue ; toute autre commande repart de zéro.</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="82" />
        <source>Unknown state</source>
        <translation>État inconnu</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="157" />
        <source>Not connected: there is no robot to stop.</source>
        <translation>Non connecté : il n'y a aucun robot à arrêter.</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="158" />
        <source>Not connected to a robot</source>
        <translation>Non connecté à un robot</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="161" />
        <source>Waiting for the robot's status</source>
        <translation>En attente de l'état du robot</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="221" />
        <source>STOP</source>
        <translation>ARRÊTER</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="222" />
        <source>Stop every joint now (Esc or Space, from anywhere in the window)</source>
        <translation>Arrête tout de suite toutes les articulations (Échap ou Espace, de n'importe où dans la fenêtre)</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="223" />
        <source>Stop the robot</source>
        <translation>Arrêter le robot</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="224" />
        <source>Halts every joint at once. Esc or Space does the same.</source>
        <translation>Arrête toutes les articulations immédiatement. Échap ou Espace font de même.</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="225" />
        <source>Resume</source>
        <translation>Reprendre</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="226" />
        <source>Continue what the robot was doing before Stop (Ctrl+R)</source>
        <translation>Continue ce que faisait le robot avant l'arrêt (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="227" />
        <source>Resume after stop</source>
        <translation>Reprendre après l'arrêt</translation>
    </message>
    <message>
        <location filename="../app/stopbar.cpp" line="228" />
        <source>Robot state</source>
        <translation>État du robot</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::TeachPanel</name>
    <message>
        <location filename="../app/jointjogbox.cpp" line="111" />
        <source>Base</source>
        <translation>Base</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="111" />
        <source>Shoulder</source>
        <translation>Épaule</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="112" />
        <source>Elbow</source>
        <translation>Coude</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="112" />
        <source>Wrist pitch</source>
        <translation>Inclinaison du poignet</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="113" />
        <source>Wrist roll</source>
        <translation>Rotation du poignet</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="113" />
        <source>Gripper</source>
        <translation>Pince</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="114" />
        <source>Joints</source>
        <translation>Articulations</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="116" />
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="117" />
        <source>−</source>
        <translation>−</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="118" />
        <source>+</source>
        <translation>+</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="119" />
        <source>Move %1 down</source>
        <translation>%1 : déplacer vers le bas</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="120" />
        <source>Move %1 up</source>
        <translation>%1 : déplacer vers le haut</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="121" />
        <source>Hold to keep moving %1; let go to stop</source>
        <translation>%1 : maintenez appuyé pour continuer le déplacement ; relâchez pour arrêter</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="123" />
        <source>%1 angle</source>
        <translation>%1 : angle</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="124" />
        <source>Drag to move %1; it stops when you let go</source>
        <translation>%1 : faites glisser pour déplacer ; le mouvement s'arrête quand vous relâchez</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="125" />
        <source>%1 angle now</source>
        <translation>%1 : angle actuel</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="127" />
        <source>Step:</source>
        <translation>Pas :</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="128" />
        <source>&amp;Fine (%1°)</source>
        <translation>&amp;Fin (%1°)</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="129" />
        <source>&amp;Coarse (%1°)</source>
        <translation>Gross&amp;ier (%1°)</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="130" />
        <source>Fine steps of %1 degree</source>
        <translation>Pas fins de %1 degré</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="131" />
        <source>Coarse steps of %1 degrees</source>
        <translation>Pas grossiers de %1 degrés</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="132" />
        <source>Keys: 1-6 choose a joint; Left/Right or -/+ move it (Shift with the arrows: coarse steps). Holding a button or key keeps the joint moving; letting go stops it.</source>
        <translation>Touches : 1-6 choisissent une articulation ; Gauche/Droite ou -/+ la déplacent (Maj avec les flèches : pas grossiers). Maintenir un bouton ou une touche enfoncé poursuit le déplacement ; le relâcher l'arrête.</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="88" />
        <source>Move the spoon (kept at its angle)</source>
        <translation>Déplacer la cuillère (en gardant son angle)</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="89" />
        <source>S&amp;tep:</source>
        <translation>Pa&amp;s :</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="93" />
        <source>Spoon step size</source>
        <translation>Taille du pas de la cuillère</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="94" />
        <source>&amp;Up</source>
        <translation>&amp;Haut</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="95" />
        <source>&amp;Down</source>
        <translation>&amp;Bas</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="96" />
        <source>Towards the &amp;mouth</source>
        <translation>Ve&amp;rs la bouche</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="97" />
        <source>&amp;Away from the mouth</source>
        <translation>&amp;Loin de la bouche</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="98" />
        <source>&amp;Left</source>
        <translation>&amp;Gauche</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="99" />
        <source>&amp;Right</source>
        <translation>&amp;Droite</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="100" />
        <source>Le&amp;vel the spoon</source>
        <translation>Mettre la cuillère à ni&amp;veau</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="101" />
        <source>Spoon up</source>
        <translation>Cuillère vers le haut</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="102" />
        <source>Spoon down</source>
        <translation>Cuillère vers le bas</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="103" />
        <source>Spoon towards the mouth</source>
        <translation>Cuillère vers la bouche</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="104" />
        <source>Spoon away from the mouth</source>
        <translation>Cuillère loin de la bouche</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="105" />
        <source>Spoon to the robot's left</source>
        <translation>Cuillère vers la gauche du robot</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="106" />
        <source>Spoon to the robot's right</source>
        <translation>Cuillère vers la droite du robot</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="107" />
        <source>Level the spoon</source>
        <translation>Mettre la cuillère à niveau</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="108" />
        <source>To the robot's left, looking from the robot towards the mouth</source>
        <translation>Vers la gauche du robot, en regardant du robot vers la bouche</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="109" />
        <source>To the robot's right, looking from the robot towards the mouth</source>
        <translation>Vers la droite du robot, en regardant du robot vers la bouche</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="110" />
        <source>Turn the spoon level without moving its tip</source>
        <translation>Mettre la cuillère à l'horizontale sans déplacer sa pointe</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="111" />
        <source>Spoon position</source>
        <translation>Position de la cuillère</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="131" />
        <source>Spoon tip: x %1, y %2, z %3%4; pitch %5° (0 is level)</source>
        <translation>Pointe de la cuillère : x %1, y %2, z %3%4 ; inclinaison %5° (0 = à plat)</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="49" />
        <source>Save the present pose</source>
        <translation>Mémoriser la pose actuelle</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="50" />
        <source>&amp;Pose:</source>
        <translation>&amp;Pose :</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="76" />
        <source>approach</source>
        <translation>approche</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="76" />
        <source>dip</source>
        <translation>plongée</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="77" />
        <source>scoop</source>
        <translation>ramassage</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="77" />
        <source>lift</source>
        <translation>remontée</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="72" />
        <source>Rest</source>
        <translation>Repos</translation>
    </message>
    <message>
        <location filename="../core/profilewords.cpp" line="74" />
        <source>Mouth</source>
        <translation>Bouche</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="132" />
        <location filename="../core/profilewords.cpp" line="78" />
        <source>Bowl %1: %2</source>
        <translation>Bol %1 : %2</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="53" />
        <source>Pose to save or try</source>
        <translation>Pose à mémoriser ou à essayer</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="54" />
        <source>&amp;Save pose</source>
        <translation>&amp;Mémoriser la pose</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="55" />
        <source>Save the arm's present pose to the chosen pose</source>
        <translation>Mémoriser la pose actuelle du bras dans la pose choisie</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="56" />
        <source>The feeding cycles that use this pose are checked first: reachable, within the joint limits, above the table, spoon level while carrying food</source>
        <translation>Les cycles de repas qui utilisent cette pose sont vérifiés d'abord : atteignable, dans les limites des articulations, au-dessus de la table, cuillère à plat pendant le transport de nourriture</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="58" />
        <source>A saved pose goes to the robot's working memory and to this console's profile. "Keep on the robot" stores everything in the robot's memory.</source>
        <translation>Une pose mémorisée va dans la mémoire de travail du robot et dans le profil de cette console. « Conserver sur le robot » enregistre tout dans la mémoire du robot.</translation>
    </message>
    <message>
        <location filename="../app/foodnamesbox.cpp" line="39" />
        <source>Food names</source>
        <translation>Noms des aliments</translation>
    </message>
    <message>
        <location filename="../app/foodnamesbox.cpp" line="40" />
        <source>Send &amp;names</source>
        <translation>Envoyer les &amp;noms</translation>
    </message>
    <message>
        <location filename="../app/foodnamesbox.cpp" line="41" />
        <source>Send the changed food names to the robot</source>
        <translation>Envoyer au robot les noms d'aliments modifiés</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="86" />
        <source>Try it</source>
        <translation>Essayer</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="87" />
        <source>Tr&amp;y speed:</source>
        <translation>Vitesse d'&amp;essai :</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="88" />
        <source> deg/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="89" />
        <source>Speed for trying</source>
        <translation>Vitesse pour les essais</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="90" />
        <source>&amp;Go to the chosen pose</source>
        <translation>&amp;Aller à la pose choisie</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="91" />
        <source>Go slowly to the chosen pose</source>
        <translation>Aller lentement à la pose choisie</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="92" />
        <source>&amp;Bowl:</source>
        <translation>B&amp;ol :</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="95" />
        <source>Try a &amp;whole cycle</source>
        <translation>Essayer un cycle &amp;complet</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="111" />
        <source>The robot still runs at the try speed, %1 deg/s: its own speed, %2 deg/s, goes back as soon as it takes it.</source>
        <translation>Le robot tourne encore à la vitesse d’essai, %1 °/s : sa propre vitesse, %2 °/s, revient dès qu’il l’accepte.</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="131" />
        <source>Bowl %1</source>
        <translation>Bol %1</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="168" />
        <source>Keep on the robot</source>
        <translation>Conserver sur le robot</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="169" />
        <source>The robot runs at the try speed, %1 deg/s, not its own %2 deg/s. Keeping now would store %1 deg/s as its speed.</source>
        <translation>Le robot tourne à la vitesse d’essai, %1 °/s, et non à la sienne, %2 °/s. Conserver maintenant enregistrerait %1 °/s comme sa vitesse.</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="175" />
        <source>Put %1 deg/s back, then keep</source>
        <translation>Remettre %1 °/s, puis conserver</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="177" />
        <source>Keep %1 deg/s</source>
        <translation>Conserver %1 °/s</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="200" />
        <source>Not stored: the speed could not be put back: %1</source>
        <translation>Non enregistré : la vitesse n’a pas pu être remise : %1</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="94" />
        <source>Bowl to try</source>
        <translation>Bol à essayer</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="96" />
        <source>Try a whole feeding cycle slowly</source>
        <translation>Essayer lentement un cycle de repas complet</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="97" />
        <source>&amp;Keep on the robot</source>
        <translation>Conserver sur le robo&amp;t</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="98" />
        <source>Store everything the robot holds now in its memory</source>
        <translation>Enregistrer dans sa mémoire tout ce que le robot contient maintenant</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="99" />
        <source>A try lowers the robot's speed to the try speed, runs the pose or the cycle, and puts the speed back when it is over (the cycle is done, the move arrived, or the arm is idle again). Stop works as always.</source>
        <translation>Un essai abaisse la vitesse du robot à la vitesse d'essai, exécute la pose ou le cycle, puis rétablit la vitesse une fois terminé (cycle achevé, mouvement arrivé ou bras de nouveau inactif). Arrêter fonctionne comme toujours.</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="175" />
        <source>No robot connected: connect one to teach it.</source>
        <translation>Aucun robot connecté : connectez-en un pour lui apprendre des poses.</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="179" />
        <source>Connecting to the robot…</source>
        <translation>Connexion au robot…</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="182" />
        <source>This robot's firmware does not speak this console's protocol: see the connection.</source>
        <translation>Le micrologiciel de ce robot ne parle pas le protocole de cette console : voir la connexion.</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="186" />
        <source>Waiting for the robot's status…</source>
        <translation>En attente de l'état du robot…</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="188" />
        <source>The robot is starting up (a slow move to rest); jogging works once it is done.</source>
        <translation>Le robot démarre (un déplacement lent vers le repos) ; le déplacement pas à pas fonctionnera une fois le démarrage terminé.</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="190" />
        <source>Ready. Selected joint: %1.</source>
        <translation>Prêt. Articulation sélectionnée : %1.</translation>
    </message>
    <message>
        <location filename="../app/jointjogbox.cpp" line="150" />
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="220" />
        <source>The robot stopped jogging: the jog lines stopped coming in time.</source>
        <translation>Le robot a arrêté le déplacement pas à pas : les lignes de déplacement ne sont pas arrivées à temps.</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="77" />
        <source>The robot holds: %1</source>
        <translation>Le robot contient : %1</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="45" />
        <source>Joint %1 is at its limit.</source>
        <translation>L'articulation %1 est en butée.</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="46" />
        <source>The robot refused the jog: %1</source>
        <translation>Le robot a refusé le déplacement pas à pas : %1</translation>
    </message>
    <message>
        <location filename="../app/teachpanel.cpp" line="44" />
        <source>The robot refused the move: %1</source>
        <translation>Le robot a refusé le mouvement : %1</translation>
    </message>
    <message>
        <location filename="../app/spoonjogbox.cpp" line="168" />
        <source>Not moved: %1</source>
        <translation>Non déplacé : %1</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="94" />
        <source>Not saved: %1</source>
        <translation>Non mémorisée : %1</translation>
    </message>
    <message>
        <location filename="../app/posesavebox.cpp" line="98" />
        <source>Saved the present pose as "%1" on the robot.</source>
        <translation>Pose actuelle mémorisée sous « %1 » sur le robot.</translation>
    </message>
    <message>
        <location filename="../app/foodnamesbox.cpp" line="68" />
        <source>The robot has these names already.</source>
        <translation>Le robot a déjà ces noms.</translation>
    </message>
    <message>
        <location filename="../app/foodnamesbox.cpp" line="76" />
        <source>Food names not sent: %1</source>
        <translation>Noms d’aliments non envoyés : %1</translation>
    </message>
    <message>
        <location filename="../app/foodnamesbox.cpp" line="85" />
        <source>bowl %1 "%2"</source>
        <translation>bol %1 « %2 »</translation>
    </message>
    <message>
        <location filename="../app/foodnamesbox.cpp" line="86" />
        <source>The robot has the food names: %1.</source>
        <translation>Le robot a les noms d’aliments : %1.</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="216" />
        <source>Stored: the robot keeps what it holds now after power-off.</source>
        <translation>Enregistré : le robot conserve ce qu'il contient maintenant, même après extinction.</translation>
    </message>
    <message>
        <location filename="../app/trybox.cpp" line="217" />
        <source>Not stored: %1</source>
        <translation>Non enregistré : %1</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::TextSizeMenu</name>
    <message>
        <location filename="../app/textsize.cpp" line="90" />
        <source>&amp;Text size</source>
        <translation>&amp;Taille du texte</translation>
    </message>
    <message>
        <location filename="../app/textsize.cpp" line="91" />
        <source>&amp;Larger text</source>
        <translation>Texte plus &amp;grand</translation>
    </message>
    <message>
        <location filename="../app/textsize.cpp" line="92" />
        <source>&amp;Smaller text</source>
        <translation>Texte plus &amp;petit</translation>
    </message>
    <message>
        <location filename="../app/textsize.cpp" line="93" />
        <source>&amp;Normal text</source>
        <translation>Texte &amp;normal</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::TracePlot</name>
    <message>
        <location filename="../app/traceplot.cpp" line="295" />
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location filename="../app/traceplot.cpp" line="349" />
        <source>now</source>
        <translation>maintenant</translation>
    </message>
    <message>
        <location filename="../app/traceplot.cpp" line="349" />
        <source>-%1 s</source>
        <translation>-%1 s</translation>
    </message>
    <message>
        <location filename="../app/traceplot.cpp" line="368" />
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::TrafficView</name>
    <message>
        <location filename="../app/trafficview.cpp" line="259" />
        <source>Could not save %1: %2</source>
        <translation>Impossible d'enregistrer %1 : %2</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="272" />
        <source>Save the traffic</source>
        <translation>Enregistrer le trafic</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="272" />
        <source>Text files (*.txt)</source>
        <translation>Fichiers texte (*.txt)</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="277" />
        <source>Not saved</source>
        <translation>Non enregistré</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/trafficview.cpp" line="283" />
        <source>Paused: %n new line(s) not shown</source>
        <translation>
            <numerusform>En pause : %n nouvelle ligne non affichée</numerusform>
            <numerusform>En pause : %n nouvelles lignes non affichées</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="285" />
        <source>Paused</source>
        <translation>En pause</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/trafficview.cpp" line="287" />
        <source>%n line(s) kept (at most %1)</source>
        <translation>
            <numerusform>%n ligne conservée (au plus %1)</numerusform>
            <numerusform>%n lignes conservées (au plus %1)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="292" />
        <source>Hide &amp;status lines</source>
        <translation>Masquer les lignes d'é&amp;tat</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="293" />
        <source>Hide the robot's 20 Hz status telemetry, so that commands and replies stand out</source>
        <translation>Masque la télémétrie d'état du robot (20 Hz), pour faire ressortir les commandes et les réponses</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="294" />
        <source>Hide status telemetry lines</source>
        <translation>Masquer les lignes de télémétrie d'état</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="295" />
        <source>Contin&amp;ue</source>
        <translation>Contin&amp;uer</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="295" />
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="296" />
        <source>Freeze the view; lines are still recorded meanwhile</source>
        <translation>Fige l'affichage ; les lignes continuent d'être enregistrées</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="297" />
        <source>Pause the traffic view</source>
        <translation>Mettre en pause l'affichage du trafic</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="298" />
        <source>Cl&amp;ear</source>
        <translation>Effa&amp;cer</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="299" />
        <source>Clear the traffic view</source>
        <translation>Effacer l'affichage du trafic</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="300" />
        <source>&amp;Copy</source>
        <translation>Cop&amp;ier</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="301" />
        <source>Copy the selected lines, or all lines shown when nothing is selected</source>
        <translation>Copie les lignes sélectionnées, ou toutes les lignes affichées s'il n'y a pas de sélection</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="302" />
        <source>Copy traffic lines</source>
        <translation>Copier les lignes du trafic</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="303" />
        <source>&amp;Decode them</source>
        <translation>&amp;Les décoder</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="304" />
        <source>Show each status line as its fields: state, joint angles in degrees, ZX distance and flags</source>
        <translation>Afficher chaque ligne d'état par champs : état, angles des articulations en degrés, distance ZX et indicateurs</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="305" />
        <source>Decode status lines into fields</source>
        <translation>Décoder les lignes d'état en champs</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="306" />
        <source>Sa&amp;ve...</source>
        <translation>En&amp;registrer...</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="307" />
        <source>Save every kept line, status lines included, to a text file</source>
        <translation>Enregistrer toutes les lignes conservées, lignes d'état comprises, dans un fichier texte</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="308" />
        <source>Save the traffic to a file</source>
        <translation>Enregistrer le trafic dans un fichier</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="309" />
        <source>Protocol traffic</source>
        <translation>Trafic du protocole</translation>
    </message>
    <message>
        <location filename="../app/trafficview.cpp" line="310" />
        <source>Lines sent to the robot are marked with a right arrow, lines received with a left arrow</source>
        <translation>Les lignes envoyées au robot sont marquées d'une flèche vers la droite, les lignes reçues d'une flèche vers la gauche</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::UnlockBox</name>
    <message>
        <location filename="../app/unlockbox.cpp" line="18" />
        <source>Setup lock</source>
        <translation>Verrouillage de la configuration</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="28" />
        <source>Caregiver code</source>
        <translation>Code aidant</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="33" />
        <source>New caregiver code</source>
        <translation>Nouveau code aidant</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="34" />
        <source>Remember for this profile (kept on this computer)</source>
        <translation>Mémoriser pour ce profil (conservé sur cet ordinateur)</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="37" />
        <source>Unlock</source>
        <translation>Déverrouiller</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="40" />
        <source>Lock now</source>
        <translation>Verrouiller maintenant</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="43" />
        <source>Set code</source>
        <translation>Définir le code</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="56" />
        <source>Code:</source>
        <translation>Code :</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="60" />
        <source>New code:</source>
        <translation>Nouveau code :</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="95" />
        <source>No caregiver code is set: anyone paired with the robot can move the arm and change its setup. Set a code below.</source>
        <translation>Aucun code aidant n'est défini : toute personne appairée au robot peut bouger le bras et modifier sa configuration. Définissez un code ci-dessous.</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="99" />
        <source>Locked: enter the caregiver code to move the arm by hand or change the setup. Orders and stop work without it.</source>
        <translation>Verrouillé : saisissez le code aidant pour déplacer le bras manuellement ou modifier la configuration. Les demandes et l'arrêt fonctionnent sans code.</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="103" />
        <source>Unlocked for this session; the robot locks again after about 10 minutes unused.</source>
        <translation>Déverrouillé pour cette session ; le robot se verrouille de nouveau après environ 10 minutes d'inactivité.</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="106" />
        <source>The robot's record of the code is damaged: nothing unlocks it. Switch the robot off and on, and set a new code during its first 4 seconds (docs/protocol.md).</source>
        <translation>L'enregistrement du code dans le robot est endommagé : rien ne peut le déverrouiller. Éteignez et rallumez le robot, puis définissez un nouveau code pendant ses 4 premières secondes (docs/protocol.md).</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="110" />
        <source>Not connected.</source>
        <translation>Non connecté.</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="117" />
        <source>(none yet)</source>
        <translation>(aucun pour l'instant)</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="138" />
        <location filename="../app/unlockbox.cpp" line="149" />
        <source>A code is %1 to %2 characters, no spaces.</source>
        <translation>Un code compte de %1 à %2 caractères, sans espace.</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="141" />
        <source>Unlocked.</source>
        <translation>Déverrouillé.</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="158" />
        <source>The code is removed: the setup is open.</source>
        <translation>Le code est supprimé : la configuration est accessible.</translation>
    </message>
    <message>
        <location filename="../app/unlockbox.cpp" line="158" />
        <source>The code is set.</source>
        <translation>Le code est défini.</translation>
    </message>
</context>
<context>
    <name>spoonful::ui::VoicePanel</name>
    <message>
        <location filename="../app/voicepanel.cpp" line="127" />
        <source>&amp;Phrase:</source>
        <translation>&amp;Phrase :</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="128" />
        <source>Phrase to send to the robot</source>
        <translation>Phrase à envoyer au robot</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="129" />
        <source>e.g. I want soup</source>
        <translation>par ex. je veux de la soupe</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="130" />
        <source>What a phone's voice app would send; Enter sends it</source>
        <translation>Ce qu'enverrait l'application vocale d'un téléphone ; Entrée l'envoie</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="131" />
        <source>&amp;Send</source>
        <translation>&amp;Envoyer</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="132" />
        <source>Send the phrase to the robot</source>
        <translation>Envoyer la phrase au robot</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="133" />
        <source>The robot will read:</source>
        <translation>Le robot comprendra :</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="134" />
        <source>What the robot will make of the phrase</source>
        <translation>Ce que le robot comprendra de la phrase</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="135" />
        <source>&amp;History</source>
        <translation>&amp;Historique</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="136" />
        <source>Phrase</source>
        <translation>Phrase</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="136" />
        <source>Understood as</source>
        <translation>Compris comme</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="136" />
        <source>Reply</source>
        <translation>Réponse</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="136" />
        <source>What followed</source>
        <translation>Ce qui a suivi</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="137" />
        <source>Phrases sent and what the robot did</source>
        <translation>Phrases envoyées et ce qu'a fait le robot</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="138" />
        <source>C&amp;lear history</source>
        <translation>Effa&amp;cer l'historique</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="139" />
        <source>Clear the history</source>
        <translation>Effacer l'historique</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="158" />
        <source>Type what the person would say. The robot matches it against its food names as it would a phone's voice app.</source>
        <translation>Saisissez ce que dirait la personne. Le robot le compare à ses noms d'aliments, comme il le ferait pour l'application vocale d'un téléphone.</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="160" />
        <source>No robot connected: phrases can be sent once a robot is connected.</source>
        <translation>Aucun robot connecté : vous pourrez envoyer des phrases une fois un robot connecté.</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="167" />
        <source>too long: the robot takes at most %1 bytes</source>
        <translation>trop longue : le robot accepte au plus %1 octets</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="169" />
        <source>bowl %1: %2</source>
        <translation>bol %1 : %2</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="170" />
        <source>stop</source>
        <translation>arrêter</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="171" />
        <source>resume</source>
        <translation>reprendre</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="172" />
        <source>none: no food name is close</source>
        <translation>rien : aucun nom d'aliment n'est proche</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="173" />
        <source>ambiguous: %1 or %2</source>
        <translation>ambiguë : %1 ou %2</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="174" />
        <source>nothing to send</source>
        <translation>rien à envoyer</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="175" />
        <source>refused: the phrase says no to a food, so nothing moves</source>
        <translation>refusée : la phrase dit non à un aliment, donc rien ne bouge</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="176" />
        <source>refused: the text is damaged (not valid UTF-8)</source>
        <translation>refusée : le texte est endommagé (UTF-8 non valide)</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="187" />
        <source>(no robot connected: its food names are not known)</source>
        <translation>(aucun robot connecté : ses noms d'aliments sont inconnus)</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="211" />
        <source>sent…</source>
        <translation>envoyée…</translation>
    </message>
    <message>
        <location filename="../app/voicepanel.cpp" line="234" />
        <source>error %1: %2</source>
        <translation>erreur %1 : %2</translation>
    </message>
</context>
</TS>